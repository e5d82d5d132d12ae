// core/image/framebuffer.h: the color buffer and the depth buffer the tiler fills.
//
// The tiler thinks in OpenGL window coordinates (y up, row 0 at the bottom); the color
// buffer is an Image, stored top row first, so put() flips y once, here.
// Depth is kept as OpenGL keeps a 24-bit depth buffer: 0 at the near plane, 2^24 - 1 at
// the far plane, and the depth test is GL_LESS.
// A depth-only target (a pass that only loads depths, as a shadow buffer is loaded) has
// no color: hasColor() is false and color is empty.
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
    Image color;                       // top row first, as PNG (empty: a depth-only target)
    std::vector<std::uint32_t> depth;  // window order: row 0 at the bottom

    Framebuffer() = default;
    // A depth-only target, every element cleared to the far plane.
    static Framebuffer depthOnly(int width, int height);
    // The image and its depth buffer, cleared to a color and to the far plane.
    Framebuffer(int width, int height, glm::vec3 background)
        : Framebuffer(width, height, std::array<std::uint8_t, 3>{toByte(background.r), toByte(background.g), toByte(background.b)}) {}
    Framebuffer(int width, int height, std::array<std::uint8_t, 3> c);

    int width() const { return w_; }
    int height() const { return h_; }
    bool hasColor() const { return !color.rgb.empty(); }

    // The pixel at window (x, y), y up (a target with color only).
    std::uint8_t* pixel(int x, int y) { return color.at(x, h_ - 1 - y); }
    std::uint32_t& depthAt(int x, int y) { return depth[std::size_t(y) * w_ + x]; }
    std::uint32_t depthAt(int x, int y) const { return depth[std::size_t(y) * w_ + x]; }

    // Rows rowMin..rowMax (window order, y up) cleared again, to the color it was made
    // with and the far plane: a target kept from frame to frame is cleared so, a band of
    // rows by the thread that then fills them.
    void clearRows(int rowMin, int rowMax);
    std::array<std::uint8_t, 3> clearColor() const { return clearColor_; }

private:
    int w_ = 0, h_ = 0;
    std::array<std::uint8_t, 3> clearColor_{};
};

}  // namespace rs
