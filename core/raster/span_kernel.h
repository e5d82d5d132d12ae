// core/raster/span_kernel.h: the depth and color of a run of pixels at once.
//
// The tiler's inner loop, split in two: this part works out the values of up to kChunk
// pixels of a span (no branches, so the compiler makes SIMD code of it, and an AVX2
// version where the processor has it, chosen at run time), and the tiler then does each
// pixel's depth test and write in order. Every version does the same float and double
// operations in the same order, so the pixels are the same on every machine.
#pragma once

#include <cstdint>

namespace rs {

constexpr int kChunk = 64;

// The values at the chunk's first pixel and their change per pixel.
struct ChunkInput {
    double depth, depthInc;  // window depth in 24-bit steps, + 0.5 (so truncation rounds)
    double q, qInc;          // 1 / w (1 when screen-linear)
    double r, rInc, g, gInc, b, bInc;  // the color times q
};

struct ChunkValues {
    std::int32_t depth[kChunk];                   // 24-bit depth, clamped to 0 .. 2^24 - 1
    std::int32_t oldDepth[kChunk];                // what the depth buffer held
    std::uint8_t passed[kChunk];                  // 1: the depth test passed (or there is none)
    std::int32_t r[kChunk], g[kChunk], b[kChunk];  // the color as 0..255
    float fr[kChunk], fg[kChunk], fb[kChunk];      // the color before rounding
};

// Depth, the depth test and the Gouraud color c = (c q) / q of pixels 0..n-1 (n <= kChunk).
// stored is the depth buffer at the chunk's first pixel, or null for no depth test; it is
// updated where the test passes (the pixels of one span are all different, so they can
// be tested together).
// keep: also fill oldDepth, fr, fg, fb (a recording wants them; the fast path does not).
void gouraudChunk(const ChunkInput& in, int n, std::uint32_t* stored, ChunkValues& out, bool keep);

// Depth and the depth test only (flat shading's color is the same in every pixel).
void depthChunk(const ChunkInput& in, int n, std::uint32_t* stored, ChunkValues& out, bool keep);

}  // namespace rs
