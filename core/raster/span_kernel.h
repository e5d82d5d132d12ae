// core/raster/span_kernel.h: one pixel of a span, and the fast path's runs of pixels.
//
// A span's pixel k (x = xleft + k) gets its depth and (Gouraud) color from the span's
// start and its change per pixel, as llvmpipe computes them: depth in double (24-bit
// steps), the color in float, perspective-correct as c = (c/w at k) * 1 / (1/w at k).
// depthAt, wAt and colorAt are that arithmetic, written once: the recorder's loop (the
// notes' loop in tiler.h) calls them a pixel at a time, and the fast path's chunk
// kernels below call them for up to kChunk pixels at once (no branches, so the compiler
// makes SIMD code of it, and an AVX2 version where the processor has it, chosen at run
// time). Every pixel's numbers depend only on k, never on how the span is cut into
// chunks, so both give the same image (the bit-identity tests hold them to it).
#pragma once

#include <cstdint>

#include "core/image/image.h"

namespace rs {

constexpr int kChunk = 64;

// A span's values at its first pixel and their change per pixel.
struct SpanInput {
    double depth = 0, depthInc = 0;  // window depth in 24-bit steps (+ 0.5, so truncation rounds)
    // Or (the light pass) the depth from a float plane as llvmpipe finds it (depth_plane.h):
    // z0 + dzdx x + dzdy y at the pixel's integer x = x0 + k and row y, plus the offset.
    bool plane = false;
    float z0 = 0, dzdx = 0, dzdy = 0, offset = 0, x0 = 0, y = 0;
    float q = 1, qInc = 0;           // 1/w (1 when screen-linear)
    float c[3] = {0, 0, 0};          // the color times q (Gouraud)
    float cInc[3] = {0, 0, 0};
};

// A plane's depth at pixel k in window units, before it is clamped and rounded. Each
// product is added with one rounding, as a fused multiply-add does: the product of two
// floats is exact in double, and the double sum rounded to float is the fused result (but
// for a double rounding, on about one sum in 2^29).
inline float planeDepth(const SpanInput& in, int k) {
    float xz = float(double(in.dzdx) * double(in.x0 + float(k)) + double(in.z0));
    float z = float(double(in.dzdy) * double(in.y) + double(xz));
    return z + in.offset;
}

// That depth clamped to 0..1 and rounded to the nearest 24-bit step (halves to even), in
// float as llvmpipe does.
inline std::int32_t planeDepthAt(const SpanInput& in, int k) {
    float z = planeDepth(in, k);
    z = z > 0.0f ? z : 0.0f;
    z = z < 1.0f ? z : 1.0f;
    // To the nearest integer, halves to even: below 2^23 by adding and taking away 2^23
    // (the float sum keeps no fraction); from 2^23 on every float is already an integer.
    float r = z * 16777215.0f;
    r = r < 8388608.0f ? (r + 8388608.0f) - 8388608.0f : r;
    return static_cast<std::int32_t>(r);
}

// Pixel k's depth, 24 bits, clamped to 0 .. 2^24 - 1. The near and far planes have cut
// every polygon and every corner is finite (edges.cpp fills nothing otherwise), so a
// pixel's depth lies within its corners' depths, give or take rounding: far inside the
// int32 range, and the conversion before the clamp is exact (eight pixels to an AVX2
// instruction in the integer clamps).
inline std::int32_t steppedDepthAt(const SpanInput& in, int k) {
    std::int32_t d = static_cast<std::int32_t>(in.depth + k * in.depthInc);
    d = d < 0 ? 0 : d;
    return d > 16777215 ? 16777215 : d;
}

// Pixel k's depth, whichever way the span finds it.
inline std::int32_t depthAt(const SpanInput& in, int k) {
    return in.plane ? planeDepthAt(in, k) : steppedDepthAt(in, k);
}

// Pixel k's 1/w, its w, and one channel of its color, (c q at k) * w.
inline float inverseWAt(const SpanInput& in, int k) { return in.q + float(k) * in.qInc; }
inline float wAt(const SpanInput& in, int k) { return 1.0f / inverseWAt(in, k); }
inline float colorAt(const SpanInput& in, int channel, int k, float w) {
    return (in.c[channel] + float(k) * in.cInc[channel]) * w;
}

struct ChunkValues {
    std::int32_t depth[kChunk];                   // 24-bit depth
    std::uint8_t passed[kChunk];                  // 1: the depth test passed (or there is none)
    std::int32_t r[kChunk], g[kChunk], b[kChunk];  // the color as 0..255 (int32: 8 to an AVX2 register)
};

// Depth, the depth test and the Gouraud color of pixels k0 .. k0 + n - 1 (n <= kChunk),
// into out[0 .. n - 1]. stored is the depth buffer at pixel k0, or null for no depth
// test; it is updated where the test passes (GL_LESS).
void gouraudChunk(const SpanInput& in, int k0, int n, std::uint32_t* stored, ChunkValues& out);

// Depth and the depth test only (flat shading's color is the same in every pixel).
void depthChunk(const SpanInput& in, int k0, int n, std::uint32_t* stored, ChunkValues& out);

// A whole span of n pixels at once, eight pixels to an instruction (AVX2 intrinsics):
// each pixel's depth, the depth test and write (stored: the depth buffer at pixel 0, or
// null for no test), then the bytes of each pixel that passed into pixels (the color
// buffer at pixel 0, 3 bytes a pixel, or null for a depth-only target): the Gouraud color
// (SpanFill::gouraud) or the one color flat[0..2] (SpanFill::oneColor). The same
// arithmetic as depthAt, wAt, colorAt and byteValue, in the same order, so the same
// numbers as the per-pixel loop, bit for bit (span_kernel_test.cpp holds it to that). Only
// for a stepped depth (not in.plane). roomAfter: pixels of the row after the span's last
// one; where eight pixels fit in the row, their bytes are read and written back whole,
// unchanged where the test failed (a row is one thread's), else pixel by pixel.
// Returns false, doing nothing, where the processor has no AVX2 (or the build is not
// x86-64): the caller then takes the chunk loops.
enum class SpanFill { depthOnly, oneColor, gouraud };
bool spanEightAtATime(SpanFill fill, const SpanInput& in, int n, std::uint32_t* stored, std::uint8_t* pixels,
                      const std::uint8_t* flat, int roomAfter);
// Whether spanEightAtATime runs here (this processor has AVX2).
bool hasEightAtATime();

}  // namespace rs
