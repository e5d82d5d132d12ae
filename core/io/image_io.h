// core/io/image_io.h: PNG and BMP files in and out (stb_image, stb_image_write).
#pragma once

#include <string>

#include "core/image/image.h"

namespace rs {

// Reads a PNG or BMP (the notes' 24-bit BMP) image as 8-bit RGB.
Image readImage(const std::string& path);  // throws LoadError

// The same from the file's bytes; name stands for the file in messages.
Image decodeImage(const std::string& bytes, const std::string& name);

// Writes a PNG atomically (files.h); throws std::runtime_error naming the path on failure.
void writePng(const std::string& path, const Image& image);

}  // namespace rs
