// core/raster/framebuffer.h: the color buffer and the depth buffer the tiler fills.
//
// The tiler thinks in OpenGL window coordinates (y up, row 0 at the bottom); the color
// buffer is an Image, stored top row first, so put() flips y once, here.
// Depth is kept as OpenGL keeps a 24-bit depth buffer: 0 at the near plane, 2^24 - 1 at
// the far plane, and the depth test is GL_LESS.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "core/image/image.h"

namespace rs {

inline constexpr std::uint32_t kDepthFar = (1u << 24) - 1;  // the cleared depth

// A window depth z in 0..1 as a 24-bit depth value, rounded to nearest.
inline std::uint32_t toDepth24(double z) {
    z = z < 0 ? 0 : (z > 1 ? 1 : z);
    return static_cast<std::uint32_t>(z * kDepthFar + 0.5);
}

struct Framebuffer {
    Image color;                       // top row first, as PNG
    std::vector<std::uint32_t> depth;  // window order: row 0 at the bottom

    Framebuffer() = default;
    Framebuffer(int width, int height, glm::vec3 background)
        : Framebuffer(width, height, std::array<std::uint8_t, 3>{toByte(background.r), toByte(background.g), toByte(background.b)}) {}
    Framebuffer(int width, int height, std::array<std::uint8_t, 3> c)
        : color(width, height), depth(std::size_t(width) * height, kDepthFar) {
        // The clear color in the first row, then that row copied down the image.
        std::size_t row = std::size_t(width) * 3;
        for (std::size_t i = 0; i < row; i += 3) std::copy_n(c.data(), 3, &color.rgb[i]);
        for (int y = 1; y < height; ++y) std::copy_n(color.rgb.data(), row, &color.rgb[y * row]);
    }

    int width() const { return color.width; }
    int height() const { return color.height; }

    // The pixel at window (x, y), y up.
    std::uint8_t* pixel(int x, int y) { return color.at(x, color.height - 1 - y); }
    std::uint32_t& depthAt(int x, int y) { return depth[std::size_t(y) * color.width + x]; }
};

}  // namespace rs
