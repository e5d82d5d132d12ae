// core/raster/eight_texels.h: the texture's part of the eight-pixels-at-a-time fills
// (span_textured.cpp, the fast path's; span_recorded.cpp, the recording's): (s, t) at
// eight pixels as texcoordAt gives them, and the texel nearestTexel reads there, the same
// numbers to the bit. AVX2 intrinsics, x86-64 only, called only where the processor has
// AVX2 (hasEightAtATime).
#pragma once

#include "core/raster/eight.h"

#if defined(__x86_64__)

#include <glm/glm.hpp>

#include "core/raster/span_textured.h"
#include "core/texture/stepping.h"
#include "core/texture/texture.h"

namespace rs::eight {

#define RS_AVX2 __attribute__((target("avx2"), always_inline)) inline

// One axis's texel index at the eight pixels, from the float coordinate s: texelCoordinate
// (s n, or s clamped to 0..1 times n), floored, wrapped (repeat: a mask for a side that
// is a power of two, else each lane's wrapInteger; clamp: at most n - 1). False where a
// pixel that passed has s not finite or s n beyond the int32 range: the caller takes
// nearestTexel for those eight.
__attribute__((target("avx2"))) inline bool texelIndex(__m256 s, int size, TextureWrap wrap, __m256i pass, __m256i& index) {
    const __m256 infinity = _mm256_set1_ps(__builtin_inff());
    const __m256 magnitude = _mm256_andnot_ps(_mm256_set1_ps(-0.0f), s);
    __m256i finite = _mm256_castps_si256(_mm256_cmp_ps(magnitude, infinity, _CMP_LT_OQ));
    if (!_mm256_testc_si256(finite, pass)) return false;  // a passing pixel's s is not finite
    const __m256d n = _mm256_set1_pd(double(size)), zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
    const __m256d limit = _mm256_set1_pd(2147483647.0);
    __m128i half[2];
    for (int h = 0; h < 2; ++h) {
        __m256d d = _mm256_cvtps_pd(h == 0 ? _mm256_castps256_ps128(s) : _mm256_extractf128_ps(s, 1));
        if (wrap == TextureWrap::clamp) d = _mm256_min_pd(_mm256_max_pd(d, zero), one);
        __m256d c = _mm256_floor_pd(_mm256_mul_pd(d, n));
        __m256d outside = _mm256_cmp_pd(_mm256_andnot_pd(_mm256_set1_pd(-0.0), c), limit, _CMP_NLT_UQ);
        __m128i passHalf = h == 0 ? _mm256_castsi256_si128(pass) : _mm256_extracti128_si256(pass, 1);
        // (a double lane is outside where its pass lane, widened, is set)
        __m256i passWide = _mm256_cvtepi32_epi64(passHalf);
        if (!_mm256_testz_si256(_mm256_castpd_si256(outside), passWide)) return false;
        half[h] = _mm256_cvttpd_epi32(c);
    }
    __m256i i = _mm256_set_m128i(half[1], half[0]);
    if (wrap == TextureWrap::clamp) {
        index = _mm256_min_epi32(i, _mm256_set1_epi32(size - 1));
    } else if ((size & (size - 1)) == 0) {
        index = _mm256_and_si256(i, _mm256_set1_epi32(size - 1));
    } else {
        alignas(32) std::int32_t lane[8];
        _mm256_store_si256(reinterpret_cast<__m256i*>(lane), i);
        for (int& v : lane) v = wrapInteger(v, size);
        index = _mm256_load_si256(reinterpret_cast<const __m256i*>(lane));
    }
    return true;
}

// What stays the same along the span, set up once: w's and (s, t)'s start and step, and
// for affine stepping the exact (s, t) at its two ends (TexcoordStepper's a and b).
struct Setup {
    __m256d q0, qInc, s0, sInc, t0, tInc;
    bool affine;
    __m256d as, at, bs, bt, last;  // affine: a, b - a, n - 1
};
RS_AVX2 Setup setUp(const TexturedSpan& t, int n) {
    const bool affine = t.stepping == TextureStepping::affine && n > 1;
    glm::dvec2 a(0), b(0);  // (the ends' two divisions only where they are used)
    if (affine) a = exactTexcoord(t.stq0, t.stqinc, 0), b = exactTexcoord(t.stq0, t.stqinc, n - 1);
    return Setup{_mm256_set1_pd(t.stq0.z), _mm256_set1_pd(t.stqinc.z), _mm256_set1_pd(t.stq0.x),
                 _mm256_set1_pd(t.stqinc.x), _mm256_set1_pd(t.stq0.y), _mm256_set1_pd(t.stqinc.y),
                 affine, _mm256_set1_pd(a.x), _mm256_set1_pd(a.y),
                 _mm256_set1_pd(b.x - a.x), _mm256_set1_pd(b.y - a.y), _mm256_set1_pd(double(n - 1))};
}

// (s, t) at the eight pixels, in float, as texcoordAt gives them: hyperbolic, (s/w at k)
// times w; affine, a + (b - a) k / (n - 1).
RS_AVX2 void texcoords(const Setup& u, const Lanes& l, __m256d wlo, __m256d whi, __m256& s, __m256& t) {
    if (u.affine) {
        __m256d flo = _mm256_div_pd(l.lo, u.last), fhi = _mm256_div_pd(l.hi, u.last);
        s = toFloat(_mm256_add_pd(u.as, _mm256_mul_pd(u.bs, flo)), _mm256_add_pd(u.as, _mm256_mul_pd(u.bs, fhi)));
        t = toFloat(_mm256_add_pd(u.at, _mm256_mul_pd(u.bt, flo)), _mm256_add_pd(u.at, _mm256_mul_pd(u.bt, fhi)));
        return;
    }
    s = toFloat(_mm256_mul_pd(stepped(u.s0, u.sInc, l.lo), wlo),
                       _mm256_mul_pd(stepped(u.s0, u.sInc, l.hi), whi));
    t = toFloat(_mm256_mul_pd(stepped(u.t0, u.tInc, l.lo), wlo),
                       _mm256_mul_pd(stepped(u.t0, u.tInc, l.hi), whi));
}

// Each passing pixel's texel, its column and row: eight at once, or (rarely: s not finite,
// or past the int32 range) nearestTexel one by one.
RS_AVX2 void texelsAt(const TexturedSpan& t, __m256 s, __m256 tc, __m256i pass, int passed, std::int32_t column[8],
                      std::int32_t row[8]) {
    const Texture& texture = *t.texture;
    __m256i ci, ri;
    if (texelIndex(s, texture.columns, t.wrap, pass, ci) && texelIndex(tc, texture.rows, t.wrap, pass, ri)) {
        _mm256_store_si256(reinterpret_cast<__m256i*>(column), ci);
        _mm256_store_si256(reinterpret_cast<__m256i*>(row), ri);
    } else {
        alignas(32) float sl[8], tl[8];
        _mm256_store_ps(sl, s);
        _mm256_store_ps(tl, tc);
        for (int m = passed; m != 0; m &= m - 1) {
            int i = __builtin_ctz(unsigned(m));
            glm::ivec2 texel = nearestTexel(texture, glm::vec2(sl[i], tl[i]), t.wrap);
            column[i] = texel.x, row[i] = texel.y;
        }
    }
}

// The first of texel (column, row)'s three bytes.
RS_AVX2 const std::uint8_t* texelAt(const Texture& t, std::int32_t column, std::int32_t row) {
    return reinterpret_cast<const std::uint8_t*>(t.texels.data()) +
           3 * (std::size_t(row) * std::size_t(t.columns) + std::size_t(column));
}

// The texels (column, row) of the lanes in `lanes` (all ones or all zeros each), each as one
// int32 of its three bytes, r | g << 8 | b << 16 (0 in the other lanes): a gather of four
// bytes at each texel's first, the fourth dropped. The array's last texel has no byte after
// it, so a group that reads it reads its lanes one by one.
RS_AVX2 __m256i texelWords(const Texture& t, const std::int32_t column[8], const std::int32_t row[8], __m256i lanes) {
    const __m256i index =
        _mm256_add_epi32(_mm256_mullo_epi32(_mm256_load_si256(reinterpret_cast<const __m256i*>(row)),
                                            _mm256_set1_epi32(t.columns)),
                         _mm256_load_si256(reinterpret_cast<const __m256i*>(column)));
    const __m256i last = _mm256_and_si256(lanes, _mm256_cmpeq_epi32(index, _mm256_set1_epi32(t.columns * t.rows - 1)));
    if (!_mm256_testz_si256(last, last)) {
        alignas(32) std::int32_t words[8] = {};
        const int in = _mm256_movemask_ps(_mm256_castsi256_ps(lanes));
        for (int m = in; m != 0; m &= m - 1) {
            const int i = __builtin_ctz(unsigned(m));
            const std::uint8_t* from = texelAt(t, column[i], row[i]);
            words[i] = std::int32_t(from[0] | std::uint32_t(from[1]) << 8 | std::uint32_t(from[2]) << 16);
        }
        return _mm256_load_si256(reinterpret_cast<const __m256i*>(words));
    }
    const __m256i offset = _mm256_add_epi32(index, _mm256_add_epi32(index, index));  // 3 bytes a texel
    const __m256i words = _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), reinterpret_cast<const int*>(t.texels.data()),
                                                      offset, lanes, 1);
    return _mm256_and_si256(words, _mm256_set1_epi32(0xffffff));
}

// texelColor at the eight pixels, one channel: each byte / 255 (kByteToUnit's quotient).
RS_AVX2 __m256 texelUnit(__m256i bytes) { return _mm256_div_ps(_mm256_cvtepi32_ps(bytes), _mm256_set1_ps(255.0f)); }

// A modulated face's color, one channel, as fragment() finds it: texture(s, t) times the
// kernel's color c, plus the specular part kept apart (splitSpecular) with the sum at most 1
// (glm::min(x, 1) is 1 < x ? 1 : x, _mm256_min_ps(1, x)); its bytes.
RS_AVX2 __m256i modulatedBytes(__m256 texture, __m256 c, bool splitSpecular, __m256 specular) {
    __m256 color = _mm256_mul_ps(texture, c);
    if (splitSpecular) color = _mm256_min_ps(_mm256_set1_ps(1.0f), _mm256_add_ps(color, specular));
    return bytesOf(color);
}

#undef RS_AVX2

}  // namespace rs::eight

#endif
