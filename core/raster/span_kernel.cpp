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

}  // namespace

__attribute__((target_clones("avx2", "default")))
void gouraudChunk(const ChunkInput& in, int n, ChunkValues& out) {
    for (int k = 0; k < n; ++k) {
        out.depth[k] = depthOf(in.depth + k * in.depthInc);
        // Perspective-correct: the lerped c q divided by the lerped q.
        float w = 1.0f / float(in.q + k * in.qInc);
        float r = float(in.r + k * in.rInc) * w;
        float g = float(in.g + k * in.gInc) * w;
        float b = float(in.b + k * in.bInc) * w;
        out.fr[k] = r;
        out.fg[k] = g;
        out.fb[k] = b;
        out.r[k] = byteOf(r);
        out.g[k] = byteOf(g);
        out.b[k] = byteOf(b);
    }
}

__attribute__((target_clones("avx2", "default")))
void depthChunk(const ChunkInput& in, int n, ChunkValues& out) {
    for (int k = 0; k < n; ++k) out.depth[k] = depthOf(in.depth + k * in.depthInc);
}

}  // namespace rs
