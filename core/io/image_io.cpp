// core/io/image_io.cpp: stb's image reader and PNG writer.
#include "core/io/image_io.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstring>

#include "core/io/files.h"
#include "core/io/load_error.h"

namespace rs {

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
    writeAtomically(path, [&](const std::string& temporary) {
        return stbi_write_png(temporary.c_str(), image.width, image.height, 3, image.rgb.data(), image.width * 3) != 0;
    });
}

}  // namespace rs
