// core/io/image_io.cpp: stb's readers and writers, with atomic writes.
#include "core/io/image_io.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "core/io/load_error.h"

namespace rs {

namespace {

// A temporary name beside the target, unique to this process.
std::string temporaryName(const std::string& path) {
    return path + ".tmp-" + std::to_string(::getpid());
}

void renameInto(const std::string& temporary, const std::string& path) {
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        std::string why = std::strerror(errno);
        std::remove(temporary.c_str());
        throw std::runtime_error(path + ": cannot write: " + why);
    }
}

}  // namespace

Image readImage(const std::string& path) {
    int width = 0, height = 0, channels = 0;
    unsigned char* pixels = stbi_load(path.c_str(), &width, &height, &channels, 3);
    if (!pixels) throw LoadError(path + ": cannot read the image (" + stbi_failure_reason() + ")");
    Image image(width, height);
    std::memcpy(image.rgb.data(), pixels, image.rgb.size());
    stbi_image_free(pixels);
    return image;
}

void writePng(const std::string& path, const Image& image) {
    std::string temporary = temporaryName(path);
    if (!stbi_write_png(temporary.c_str(), image.width, image.height, 3, image.rgb.data(), image.width * 3)) {
        std::remove(temporary.c_str());
        throw std::runtime_error(path + ": cannot write the PNG (is the folder there and writable?)");
    }
    renameInto(temporary, path);
}

void writeTextFile(const std::string& path, const std::string& text) {
    std::string temporary = temporaryName(path);
    {
        std::ofstream out(temporary, std::ios::binary);
        out << text;
        if (!out.flush()) {
            std::remove(temporary.c_str());
            throw std::runtime_error(path + ": cannot write (is the folder there and writable?)");
        }
    }
    renameInto(temporary, path);
}

}  // namespace rs
