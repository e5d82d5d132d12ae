// core/texture/procedural.cpp: fakesphere as printed, and the checkerboard.
#include "core/texture/procedural.h"

#include <cmath>

#include "core/image/image.h"

namespace rs {

float fakesphere(float s, float t) {
    float r = std::sqrt((s - 0.5f) * (s - 0.5f) + (t - 0.5f) * (t - 0.5f));
    if (r < 0.3f) return 1 - r / 0.3f;  // sphere intensity
    else return 0.2f;                   // dark background
}

Texture bakeFakesphere(int columns, int rows) {
    Texture out;
    out.name = "fakesphere";
    out.columns = columns;
    out.rows = rows;
    out.texels.resize(std::size_t(columns) * std::size_t(rows));
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c) {
            std::uint8_t g = toByte(fakesphere((c + 0.5f) / float(columns), (r + 0.5f) / float(rows)));
            out.texels[std::size_t(r) * std::size_t(columns) + std::size_t(c)] = glm::u8vec3(g);
        }
    return out;
}

Texture makeCheckerboard(int size, int check, glm::vec3 color0, glm::vec3 color1) {
    Texture out;
    out.name = "checkerboard";
    out.columns = out.rows = size;
    out.texels.resize(std::size_t(size) * std::size_t(size));
    glm::u8vec3 a(toByte(color0.r), toByte(color0.g), toByte(color0.b));
    glm::u8vec3 b(toByte(color1.r), toByte(color1.g), toByte(color1.b));
    for (int r = 0; r < size; ++r)
        for (int c = 0; c < size; ++c)
            out.texels[std::size_t(r) * std::size_t(size) + std::size_t(c)] = ((r / check + c / check) % 2 == 0) ? a : b;
    return out;
}

}  // namespace rs
