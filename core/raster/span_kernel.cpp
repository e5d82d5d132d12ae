// core/raster/span_kernel.cpp: the chunk loops, written for the vectorizer.
#include "core/raster/span_kernel.h"

namespace rs {

namespace {

// A byte from c * 255 + 0.5 (the rounding of image.h's toByte), clamped to 0..255.
inline std::int32_t byteOf(float c) {
    std::int32_t v = static_cast<std::int32_t>(c * 255.0f + 0.5f);
    v = v < 0 ? 0 : v;
    return v > 255 ? 255 : v;
}

// Window depth in 24-bit steps; within a polygon it stays far inside the int32 range.
inline std::int32_t depthOf(double steps) {
    std::int32_t d = static_cast<std::int32_t>(steps);
    d = d < 0 ? 0 : d;
    return d > 16777215 ? 16777215 : d;
}

// The depth test, GL_LESS, and the depth write where it passes (keep: also the depth
// each pixel held, which only a recording needs).
template <bool keep>
inline void testDepth(const ChunkInput& in, int n, std::uint32_t* stored, ChunkValues& out) {
    if (!stored) {
        for (int k = 0; k < n; ++k) {
            out.depth[k] = depthOf(in.depth + k * in.depthInc);
            out.oldDepth[k] = 0;
            out.passed[k] = 1;
        }
        return;
    }
    for (int k = 0; k < n; ++k) {
        std::int32_t d = depthOf(in.depth + k * in.depthInc);
        std::int32_t old = std::int32_t(stored[k]);  // depths are below 2^24: signed compare is fine
        bool pass = d < old;
        out.depth[k] = d;
        if constexpr (keep) out.oldDepth[k] = old;
        out.passed[k] = pass;
        stored[k] = std::uint32_t(pass ? d : old);
    }
}

}  // namespace

// The Gouraud color in float (8 pixels to an AVX2 instruction), as llvmpipe computes it;
// the depth stays in double, where float would round 24-bit depths. keep: also the
// unrounded color, which only a recording needs.
template <bool keep>
inline void gouraudColors(const ChunkInput& in, int n, ChunkValues& out) {
    float q = float(in.q), qInc = float(in.qInc);
    float r0 = float(in.r), rInc = float(in.rInc), g0 = float(in.g), gInc = float(in.gInc);
    float b0 = float(in.b), bInc = float(in.bInc);
    for (int k = 0; k < n; ++k) {
        // Perspective-correct: the lerped c q divided by the lerped q.
        float w = 1.0f / (q + float(k) * qInc);
        float r = (r0 + float(k) * rInc) * w;
        float g = (g0 + float(k) * gInc) * w;
        float b = (b0 + float(k) * bInc) * w;
        if constexpr (keep) {
            out.fr[k] = r;
            out.fg[k] = g;
            out.fb[k] = b;
        }
        out.r[k] = byteOf(r);
        out.g[k] = byteOf(g);
        out.b[k] = byteOf(b);
    }
}

__attribute__((target_clones("avx2", "default")))
void gouraudChunk(const ChunkInput& in, int n, std::uint32_t* stored, ChunkValues& out, bool keep) {
    if (keep) {
        testDepth<true>(in, n, stored, out);
        gouraudColors<true>(in, n, out);
    } else {
        testDepth<false>(in, n, stored, out);
        gouraudColors<false>(in, n, out);
    }
}

__attribute__((target_clones("avx2", "default")))
void depthChunk(const ChunkInput& in, int n, std::uint32_t* stored, ChunkValues& out, bool keep) {
    if (keep) testDepth<true>(in, n, stored, out);
    else testDepth<false>(in, n, stored, out);
}

}  // namespace rs
