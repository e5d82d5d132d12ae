// core/image/compare.cpp: per-pixel differences and their heat map.
#include "core/image/compare.h"

#include <algorithm>
#include <cstdlib>

namespace rs {

namespace {
int pixelDifference(const std::uint8_t* p, const std::uint8_t* q) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p[c]) - int(q[c])));
    return d;
}
}  // namespace

Comparison compare(const Image& a, const Image& b) {
    Comparison result;
    result.pixels = std::int64_t(a.width) * a.height;
    double total = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            int d = pixelDifference(a.at(x, y), b.at(x, y));
            result.differing += d > 0;
            result.max = std::max(result.max, d);
            total += d;
        }
    result.mean = result.pixels ? total / double(result.pixels) : 0;
    return result;
}

Image heatMap(const Image& a, const Image& b) {
    Image out(a.width, a.height);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const std::uint8_t* p = a.at(x, y);
            std::uint8_t* o = out.at(x, y);
            int d = pixelDifference(p, b.at(x, y));
            if (d == 0) {
                // Equal: a dim gray copy of a, so the eye finds its place.
                int gray = (p[0] * 3 + p[1] * 6 + p[2]) / 10 / 4;
                o[0] = o[1] = o[2] = std::uint8_t(gray);
            } else {
                // Differing: red from 128 (a difference of 1) to 255 (32 or more).
                o[0] = std::uint8_t(std::min(255, 124 + 4 * d));
                o[1] = d >= 32 ? 255 : 0;  // large differences turn yellow
                o[2] = 0;
            }
        }
    return out;
}

}  // namespace rs
