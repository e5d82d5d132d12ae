// core/raster/eight.h: the pieces the fast path's eight-pixels-at-a-time fills share
// (span_kernel.cpp, span_textured.cpp): AVX2 intrinsics, x86-64 only, each the same
// arithmetic as its one-pixel form in span_kernel.h and image.h, in the same order, so
// the same numbers to the bit. Included only by those two files, which call it only
// where the processor has AVX2 (hasEightAtATime).
#pragma once

#if defined(__x86_64__)

#include <immintrin.h>

#include <cstdint>

#include "core/raster/span_kernel.h"

namespace rs::eight {

#define RS_AVX2 __attribute__((target("avx2"), always_inline)) inline

// Pixels k0 .. k0 + 7 of a span: k, which of them are in it (k < n), and k as float and
// as double (two halves of four).
struct Lanes {
    __m256i k, valid;
    __m256 kf;
    __m256d lo, hi;
    bool whole;  // all eight are in the span
};
RS_AVX2 Lanes lanes(int k0, int n) {
    Lanes l;
    l.k = _mm256_add_epi32(_mm256_set1_epi32(k0), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    l.valid = _mm256_cmpgt_epi32(_mm256_set1_epi32(n), l.k);
    l.kf = _mm256_cvtepi32_ps(l.k);
    l.lo = _mm256_cvtepi32_pd(_mm256_castsi256_si128(l.k));
    l.hi = _mm256_cvtepi32_pd(_mm256_extracti128_si256(l.k, 1));
    l.whole = k0 + 8 <= n;
    return l;
}

// A double number's a + k b at the eight pixels, then times w (two halves): as
// numberAt and exactTexcoord find it.
RS_AVX2 __m256d stepped(__m256d a, __m256d b, __m256d k) { return _mm256_add_pd(a, _mm256_mul_pd(k, b)); }
// The eight halves' doubles rounded to float, as float(x) does.
RS_AVX2 __m256 toFloat(__m256d lo, __m256d hi) {
    return _mm256_set_m128(_mm256_cvtpd_ps(hi), _mm256_cvtpd_ps(lo));
}

// steppedDepthAt at the eight pixels, then the depth test (GL_LESS) and write where it
// passes: which of them passed (all that are in the span, with no depth buffer). Into
// depth and old: the eight depths, and what the depth buffer held (0 with none).
RS_AVX2 __m256i depthTest(const SpanInput& in, const Lanes& l, std::uint32_t* stored, __m256i& depth, __m256i& old) {
    const __m256d start = _mm256_set1_pd(in.depth), step = _mm256_set1_pd(in.depthInc);
    __m128i dlo = _mm256_cvttpd_epi32(stepped(start, step, l.lo));
    __m128i dhi = _mm256_cvttpd_epi32(stepped(start, step, l.hi));
    depth = _mm256_min_epi32(_mm256_max_epi32(_mm256_set_m128i(dhi, dlo), _mm256_setzero_si256()),
                             _mm256_set1_epi32(16777215));
    if (!stored) {
        old = _mm256_setzero_si256();
        return l.valid;
    }
    int* at = reinterpret_cast<int*>(stored);
    old = l.whole ? _mm256_loadu_si256(reinterpret_cast<const __m256i*>(at)) : _mm256_maskload_epi32(at, l.valid);
    __m256i pass = _mm256_and_si256(l.valid, _mm256_cmpgt_epi32(old, depth));  // depth < old
    _mm256_maskstore_epi32(at, pass, depth);
    return pass;
}
RS_AVX2 __m256i depthTest(const SpanInput& in, const Lanes& l, std::uint32_t* stored) {
    __m256i depth, old;
    return depthTest(in, l, stored, depth, old);
}

// The kernel's Gouraud color channel c at the eight pixels: (c q + k cInc) w, w = 1 / (q + k qInc).
RS_AVX2 __m256 kernelW(const SpanInput& in, const Lanes& l) {
    return _mm256_div_ps(_mm256_set1_ps(1.0f),
                         _mm256_add_ps(_mm256_set1_ps(in.q), _mm256_mul_ps(l.kf, _mm256_set1_ps(in.qInc))));
}
RS_AVX2 __m256 kernelColor(const SpanInput& in, const Lanes& l, __m256 w, int c) {
    return _mm256_mul_ps(_mm256_add_ps(_mm256_set1_ps(in.c[c]), _mm256_mul_ps(l.kf, _mm256_set1_ps(in.cInc[c]))), w);
}

// byteValue: max and min return their second operand for a NaN, as byteValue's selects
// do (NaN becomes 0), then the truncation of c 255 + 0.5.
RS_AVX2 __m256i bytesOf(__m256 c) {
    c = _mm256_min_ps(_mm256_max_ps(c, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
    return _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(c, _mm256_set1_ps(255.0f)), _mm256_set1_ps(0.5f)));
}
// Three channels' bytes as one int32 a pixel, r | g << 8 | b << 16.
RS_AVX2 __m256i packed(__m256i r, __m256i g, __m256i b) {
    return _mm256_or_si256(r, _mm256_or_si256(_mm256_slli_epi32(g, 8), _mm256_slli_epi32(b, 16)));
}

// The bytes of the pixels that passed into p (pixel k0 of the span): where eight pixels
// fit in the row (roomAfter: pixels after the span's last), their 24 bytes are read, the
// passing pixels' put in, and written back whole (a row is one thread's); else pixel by pixel.
RS_AVX2 void writePixels(std::uint8_t* p, __m256i rgb, __m256i pass, int passed, int k0, int n, int roomAfter) {
    if (k0 + 8 <= n + roomAfter) {
        // Each 128-bit lane's four pixels r g b 0 packed to their 12 bytes, then 4 zeros.
        const __m256i pack = _mm256_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1,  //
                                              0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
        __m256i bytes = _mm256_shuffle_epi8(rgb, pack), mask = _mm256_shuffle_epi8(pass, pack);
        __m128i lo = _mm256_castsi256_si128(bytes), hi = _mm256_extracti128_si256(bytes, 1);
        __m128i mlo = _mm256_castsi256_si128(mask), mhi = _mm256_extracti128_si256(mask, 1);
        __m128i newLo = _mm_or_si128(lo, _mm_slli_si128(hi, 12)), newHi = _mm_srli_si128(hi, 4);
        __m128i maskLo = _mm_or_si128(mlo, _mm_slli_si128(mhi, 12)), maskHi = _mm_srli_si128(mhi, 4);
        __m128i oldLo = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
        __m128i oldHi = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p + 16));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm_blendv_epi8(oldLo, newLo, maskLo));
        _mm_storel_epi64(reinterpret_cast<__m128i*>(p + 16), _mm_blendv_epi8(oldHi, newHi, maskHi));
        return;
    }
    alignas(32) std::uint32_t color[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(color), rgb);
    for (int m = passed; m != 0; m &= m - 1) {
        int i = __builtin_ctz(unsigned(m));
        std::uint8_t* to = p + 3 * i;
        to[0] = std::uint8_t(color[i]), to[1] = std::uint8_t(color[i] >> 8), to[2] = std::uint8_t(color[i] >> 16);
    }
}

#undef RS_AVX2

}  // namespace rs::eight

#endif
