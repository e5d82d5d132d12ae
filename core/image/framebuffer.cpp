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
    : depth(std::size_t(width) * height, kDepthFar), w_(width), h_(height) {
    // The clear color in one row, then that row appended down the image (written once,
    // not zeroed first).
    color.width = width;
    color.height = height;
    std::vector<std::uint8_t> row;
    for (int x = 0; x < width; ++x) row.insert(row.end(), c.begin(), c.end());
    color.rgb.reserve(row.size() * std::size_t(height));
    for (int y = 0; y < height; ++y) color.rgb.insert(color.rgb.end(), row.begin(), row.end());
}

}  // namespace rs
