// core/image/compare.h: how far apart two images are, pixel by pixel.
//
// A pixel's difference is the largest of its three channel differences, in 0..255.
// The heat map shows equal pixels as a dim gray copy of the first image and differing
// ones in red, brighter for larger differences.
#pragma once

#include <cstdint>

#include "core/image/image.h"

namespace rs {

struct Comparison {
    std::int64_t pixels = 0;     // width * height
    std::int64_t differing = 0;  // pixels whose difference is above 0
    int max = 0;                 // the largest difference, 0..255
    double mean = 0;             // the mean difference over all pixels, 0..255
};

// Both images must be the same size (the caller checks and reports otherwise).
Comparison compare(const Image& a, const Image& b);
Image heatMap(const Image& a, const Image& b);

}  // namespace rs
