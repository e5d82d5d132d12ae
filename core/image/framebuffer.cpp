// core/image/framebuffer.cpp: clearing a target (compiled -O3: a 1024 x 1024 clear is a
// million depths and three million bytes, every frame of the fast path).
#include "core/image/framebuffer.h"

namespace rs {

Framebuffer Framebuffer::depthOnly(int width, int height) {
    Framebuffer fb;
    fb.w_ = width;
    fb.h_ = height;
    fb.depth.assign(std::size_t(width) * height, kDepthFar);
    return fb;
}

Framebuffer::Framebuffer(int width, int height, std::array<std::uint8_t, 3> c)
    : depth(std::size_t(width) * height, kDepthFar), w_(width), h_(height), clearColor_(c) {
    // The clear color in one row, then that row appended down the image (written once,
    // not zeroed first).
    color.width = width;
    color.height = height;
    std::vector<std::uint8_t> row;
    for (int x = 0; x < width; ++x) row.insert(row.end(), c.begin(), c.end());
    color.rgb.reserve(row.size() * std::size_t(height));
    for (int y = 0; y < height; ++y) color.rgb.insert(color.rgb.end(), row.begin(), row.end());
}

void Framebuffer::clearRows(int rowMin, int rowMax) {
    rowMin = std::max(rowMin, 0);
    rowMax = std::min(rowMax, h_ - 1);
    if (rowMin > rowMax) return;
    std::size_t first = std::size_t(rowMin) * w_, count = std::size_t(rowMax - rowMin + 1) * w_;
    std::fill_n(depth.begin() + std::ptrdiff_t(first), count, kDepthFar);
    if (!hasColor()) return;
    // Window rows rowMin..rowMax are image rows h - 1 - rowMax .. h - 1 - rowMin.
    std::uint8_t* p = color.at(0, h_ - 1 - rowMax);
    const std::uint8_t c0 = clearColor_[0], c1 = clearColor_[1], c2 = clearColor_[2];
    if (c0 == c1 && c1 == c2) {
        std::fill_n(p, 3 * count, c0);
    } else {
        for (std::size_t i = 0; i < count; ++i, p += 3) p[0] = c0, p[1] = c1, p[2] = c2;
    }
}

}  // namespace rs
