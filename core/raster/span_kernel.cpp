// core/raster/span_kernel.cpp: the chunk loops, written for the vectorizer.
#include "core/raster/span_kernel.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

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

// Pixel bytes of four pixels in a 128-bit lane as r g b 0 (one int32 each) packed to
// their 12 bytes, then 4 zero bytes.
#define RS_PACK_RGB 0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1

// byteValue, eight at a time: max and min return their second operand for a NaN, as
// byteValue's selects do (NaN becomes 0), then the truncation of c 255 + 0.5.
__attribute__((target("avx2"), always_inline)) inline __m256i bytesOf(__m256 c) {
    c = _mm256_min_ps(_mm256_max_ps(c, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
    return _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(c, _mm256_set1_ps(255.0f)), _mm256_set1_ps(0.5f)));
}

template <SpanFill fill>
__attribute__((target("avx2"))) void spanAvx2(const SpanInput& in, int n, std::uint32_t* stored,
                                             std::uint8_t* pixels, const std::uint8_t* flat, int roomAfter) {
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const __m256i count = _mm256_set1_epi32(n);
    const __m256d depth = _mm256_set1_pd(in.depth), depthInc = _mm256_set1_pd(in.depthInc);
    const __m256i depthMax = _mm256_set1_epi32(16777215), zeroInt = _mm256_setzero_si256();
    const __m256 q = _mm256_set1_ps(in.q), qInc = _mm256_set1_ps(in.qInc);
    const __m256 c0 = _mm256_set1_ps(in.c[0]), c1 = _mm256_set1_ps(in.c[1]), c2 = _mm256_set1_ps(in.c[2]);
    const __m256 i0 = _mm256_set1_ps(in.cInc[0]), i1 = _mm256_set1_ps(in.cInc[1]), i2 = _mm256_set1_ps(in.cInc[2]);
    const __m256 one = _mm256_set1_ps(1.0f);
    const __m256i pack = _mm256_setr_epi8(RS_PACK_RGB, RS_PACK_RGB);
    const __m256i flatColor =
        fill == SpanFill::oneColor ? _mm256_set1_epi32(int(flat[0]) | int(flat[1]) << 8 | int(flat[2]) << 16) : zeroInt;
    for (int k0 = 0; k0 < n; k0 += 8) {
        const __m256i k = _mm256_add_epi32(_mm256_set1_epi32(k0), lane);
        const __m256i valid = _mm256_cmpgt_epi32(count, k);  // k < n
        const bool whole = k0 + 8 <= n;
        // steppedDepthAt: depth + k depthInc in double, truncated, clamped.
        __m128i dlo = _mm256_cvttpd_epi32(
            _mm256_add_pd(depth, _mm256_mul_pd(_mm256_cvtepi32_pd(_mm256_castsi256_si128(k)), depthInc)));
        __m128i dhi = _mm256_cvttpd_epi32(
            _mm256_add_pd(depth, _mm256_mul_pd(_mm256_cvtepi32_pd(_mm256_extracti128_si256(k, 1)), depthInc)));
        __m256i d = _mm256_min_epi32(_mm256_max_epi32(_mm256_set_m128i(dhi, dlo), zeroInt), depthMax);
        __m256i pass = valid;
        if (stored) {
            int* at = reinterpret_cast<int*>(stored + k0);
            __m256i old = whole ? _mm256_loadu_si256(reinterpret_cast<const __m256i*>(at)) : _mm256_maskload_epi32(at, valid);
            pass = _mm256_and_si256(valid, _mm256_cmpgt_epi32(old, d));  // GL_LESS: d < old
            _mm256_maskstore_epi32(at, pass, d);
        }
        if (fill == SpanFill::depthOnly || !pixels) continue;
        const int passed = _mm256_movemask_ps(_mm256_castsi256_ps(pass));
        if (passed == 0) continue;
        __m256i rgb;
        if constexpr (fill == SpanFill::gouraud) {
            __m256 kf = _mm256_cvtepi32_ps(k);
            __m256 w = _mm256_div_ps(one, _mm256_add_ps(q, _mm256_mul_ps(kf, qInc)));  // wAt
            __m256i r = bytesOf(_mm256_mul_ps(_mm256_add_ps(c0, _mm256_mul_ps(kf, i0)), w));  // colorAt
            __m256i g = bytesOf(_mm256_mul_ps(_mm256_add_ps(c1, _mm256_mul_ps(kf, i1)), w));
            __m256i b = bytesOf(_mm256_mul_ps(_mm256_add_ps(c2, _mm256_mul_ps(kf, i2)), w));
            rgb = _mm256_or_si256(r, _mm256_or_si256(_mm256_slli_epi32(g, 8), _mm256_slli_epi32(b, 16)));
        } else {
            rgb = flatColor;
        }
        std::uint8_t* p = pixels + 3 * k0;
        if (k0 + 8 <= n + roomAfter) {
            // The eight pixels' 24 bytes, in the row: read, the passing pixels' bytes put
            // in, written back (the others' bytes as they were).
            __m256i packed = _mm256_shuffle_epi8(rgb, pack), mask = _mm256_shuffle_epi8(pass, pack);
            __m128i lo = _mm256_castsi256_si128(packed), hi = _mm256_extracti128_si256(packed, 1);
            __m128i mlo = _mm256_castsi256_si128(mask), mhi = _mm256_extracti128_si256(mask, 1);
            __m128i newLo = _mm_or_si128(lo, _mm_slli_si128(hi, 12)), newHi = _mm_srli_si128(hi, 4);
            __m128i maskLo = _mm_or_si128(mlo, _mm_slli_si128(mhi, 12)), maskHi = _mm_srli_si128(mhi, 4);
            __m128i oldLo = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
            __m128i oldHi = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p + 16));
            _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm_blendv_epi8(oldLo, newLo, maskLo));
            _mm_storel_epi64(reinterpret_cast<__m128i*>(p + 16), _mm_blendv_epi8(oldHi, newHi, maskHi));
        } else {
            alignas(32) std::uint32_t color[8];
            _mm256_store_si256(reinterpret_cast<__m256i*>(color), rgb);
            for (int m = passed; m != 0; m &= m - 1) {
                int i = __builtin_ctz(unsigned(m));
                std::uint8_t* to = p + 3 * i;
                to[0] = std::uint8_t(color[i]), to[1] = std::uint8_t(color[i] >> 8), to[2] = std::uint8_t(color[i] >> 16);
            }
        }
    }
}

#undef RS_PACK_RGB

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
