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

struct Framebuffer {
    Image color;                       // top row first, as PNG
    std::vector<std::uint32_t> depth;  // window order: row 0 at the bottom

    Framebuffer() = default;
    Framebuffer(int width, int height, glm::vec3 background)
        : Framebuffer(width, height, std::array<std::uint8_t, 3>{toByte(background.r), toByte(background.g), toByte(background.b)}) {}
    Framebuffer(int width, int height, std::array<std::uint8_t, 3> c)
        : depth(std::size_t(width) * height, kDepthFar) {
        // The clear color in one row, then that row appended down the image (written
        // once, not zeroed first).
        color.width = width;
        color.height = height;
        std::vector<std::uint8_t> row;
        for (int x = 0; x < width; ++x) row.insert(row.end(), c.begin(), c.end());
        color.rgb.reserve(row.size() * std::size_t(height));
        for (int y = 0; y < height; ++y) color.rgb.insert(color.rgb.end(), row.begin(), row.end());
    }

    int width() const { return color.width; }
    int height() const { return color.height; }

    // The pixel at window (x, y), y up.
    std::uint8_t* pixel(int x, int y) { return color.at(x, color.height - 1 - y); }
    std::uint32_t& depthAt(int x, int y) { return depth[std::size_t(y) * color.width + x]; }
};

}  // namespace rs
