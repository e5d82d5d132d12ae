// core/raster/span_kernel.cpp: the chunk loops, written for the vectorizer.
#include "core/raster/span_kernel.h"

#include "core/raster/eight.h"

namespace rs {

namespace {

// The depth test, GL_LESS, and the depth write where it passes.
// (Each loop for one way of finding depth, so that it vectorizes.)
template <bool plane>
inline std::int32_t depthOf(const SpanInput& in, int k) {
    if constexpr (plane) return planeDepthAt(in, k);
    else return steppedDepthAt(in, k);
}

template <bool plane>
inline void testDepthWith(const SpanInput& in, int k0, int n, std::uint32_t* stored, ChunkValues& out) {
    if (!stored) {
        for (int k = 0; k < n; ++k) {
            out.depth[k] = depthOf<plane>(in, k0 + k);
            out.passed[k] = 1;
        }
        return;
    }
    for (int k = 0; k < n; ++k) {
        std::int32_t d = depthOf<plane>(in, k0 + k);
        std::int32_t old = std::int32_t(stored[k]);  // depths are below 2^24: signed compare is fine
        bool pass = d < old;
        out.depth[k] = d;
        out.passed[k] = pass;
        stored[k] = std::uint32_t(pass ? d : old);
    }
}

inline void testDepth(const SpanInput& in, int k0, int n, std::uint32_t* stored, ChunkValues& out) {
    if (in.plane) testDepthWith<true>(in, k0, n, stored, out);
    else testDepthWith<false>(in, k0, n, stored, out);
}

}  // namespace

// On x86-64 each chunk is compiled twice, for AVX2 and plain, and the CPU picks; wasm
// (the browser build) has one target.
#if defined(__x86_64__)
#define RS_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define RS_CLONES
#endif

RS_CLONES
void gouraudChunk(const SpanInput& input, int k0, int n, std::uint32_t* stored, ChunkValues& out) {
    // A copy the compiler knows nothing else writes (out's bytes could alias `input`).
    const SpanInput in = input;
    testDepth(in, k0, n, stored, out);
    // The color in float (8 pixels to an AVX2 instruction), as llvmpipe computes it.
    for (int k = 0; k < n; ++k) {
        float w = wAt(in, k0 + k);
        out.r[k] = byteValue(colorAt(in, 0, k0 + k, w));  // toByte's value, kept as int32
        out.g[k] = byteValue(colorAt(in, 1, k0 + k, w));
        out.b[k] = byteValue(colorAt(in, 2, k0 + k, w));
    }
}

RS_CLONES
void depthChunk(const SpanInput& input, int k0, int n, std::uint32_t* stored, ChunkValues& out) {
    const SpanInput in = input;
    testDepth(in, k0, n, stored, out);
}

#if defined(__x86_64__)

namespace {

template <SpanFill fill>
__attribute__((target("avx2"))) void spanAvx2(const SpanInput& in, int n, std::uint32_t* stored,
                                             std::uint8_t* pixels, const std::uint8_t* flat, int roomAfter) {
    const __m256i flatColor = fill == SpanFill::oneColor
                                  ? _mm256_set1_epi32(int(flat[0]) | int(flat[1]) << 8 | int(flat[2]) << 16)
                                  : _mm256_setzero_si256();
    for (int k0 = 0; k0 < n; k0 += 8) {
        const eight::Lanes l = eight::lanes(k0, n);
        const __m256i pass = eight::depthTest(in, l, stored ? stored + k0 : nullptr);
        if (fill == SpanFill::depthOnly || !pixels) continue;
        const int passed = _mm256_movemask_ps(_mm256_castsi256_ps(pass));
        if (passed == 0) continue;
        __m256i rgb = flatColor;
        if constexpr (fill == SpanFill::gouraud) {
            __m256 w = eight::kernelW(in, l);
            rgb = eight::packed(eight::bytesOf(eight::kernelColor(in, l, w, 0)), eight::bytesOf(eight::kernelColor(in, l, w, 1)),
                                eight::bytesOf(eight::kernelColor(in, l, w, 2)));
        }
        eight::writePixels(pixels + 3 * k0, rgb, pass, passed, k0, n, roomAfter);
    }
}

}  // namespace

bool hasEightAtATime() {
    static const bool has = __builtin_cpu_supports("avx2");
    return has;
}

bool spanEightAtATime(SpanFill fill, const SpanInput& in, int n, std::uint32_t* stored, std::uint8_t* pixels,
                      const std::uint8_t* flat, int roomAfter) {
    if (in.plane || !hasEightAtATime()) return false;
    switch (fill) {
        case SpanFill::depthOnly: spanAvx2<SpanFill::depthOnly>(in, n, stored, nullptr, flat, roomAfter); break;
        case SpanFill::oneColor: spanAvx2<SpanFill::oneColor>(in, n, stored, pixels, flat, roomAfter); break;
        case SpanFill::gouraud: spanAvx2<SpanFill::gouraud>(in, n, stored, pixels, flat, roomAfter); break;
    }
    return true;
}

#else

bool hasEightAtATime() { return false; }
bool spanEightAtATime(SpanFill, const SpanInput&, int, std::uint32_t*, std::uint8_t*, const std::uint8_t*, int) {
    return false;
}

#endif

}  // namespace rs
