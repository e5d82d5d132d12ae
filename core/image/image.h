// core/image/image.h: an 8-bit RGB picture, stored top row first (as PNG stores it).
//
// Renderers think in OpenGL window coordinates (y up, row 0 at the bottom); at(x, y)
// here is PNG order, row 0 at the top. See CONVENTIONS.md.
#pragma once

#include <cstdint>
#include <vector>

namespace rs {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, top row first

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}

    std::uint8_t* at(int x, int y) { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
    const std::uint8_t* at(int x, int y) const {
        return &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    }
};

// A color channel in [0, 1] to 0..255, rounding to nearest as Mesa does: clamp to
// [0, 1], then c * 255 + 0.5 truncated. Defined for every float: NaN and anything below
// 0 give 0, anything above 1 (infinity too) gives 255. Written with selects, so the
// compiler vectorizes the tiler's loops.
inline int byteValue(float c) {
    c = c > 0.0f ? c : 0.0f;  // NaN > 0 is false: NaN becomes 0 here
    c = c < 1.0f ? c : 1.0f;
    return static_cast<int>(c * 255.0f + 0.5f);  // 0..255
}
inline std::uint8_t toByte(float c) { return static_cast<std::uint8_t>(byteValue(c)); }

}  // namespace rs
