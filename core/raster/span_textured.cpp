// core/raster/span_textured.cpp: textured spans eight pixels at a time (span_textured.h).
#include "core/raster/span_textured.h"

#include "core/raster/eight_texels.h"

namespace rs {

#if defined(__x86_64__)

namespace {

using namespace eight;

#define RS_AVX2 __attribute__((target("avx2"), always_inline)) inline

// Modulate (modulatedBytes, eight_texels.h): the texel times the kernel's color, plus the
// specular part kept apart (0 where the pass does not carry it); each channel's byte,
// packed a pixel to an int32.
RS_AVX2 __m256i modulated(const TexturedSpan& t, const SpanInput& in, const eight::Lanes& l, __m256d wlo,
                          __m256d whi, const std::int32_t column[8], const std::int32_t row[8], __m256i pass) {
    const __m256i words = texelWords(*t.texture, column, row, pass);
    const __m256 kw = eight::kernelW(in, l);
    __m256i channel[3];
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) {
        __m256 texel = texelUnit(_mm256_and_si256(_mm256_srli_epi32(words, 8 * c), _mm256_set1_epi32(0xff)));
        __m256 specular = _mm256_setzero_ps();
        if (t.splitSpecular && t.hasSpecular) {
            const __m256d base = _mm256_set1_pd(t.specular0[c]), step = _mm256_set1_pd(t.specularInc[c]);
            specular = eight::toFloat(_mm256_mul_pd(eight::stepped(base, step, l.lo), wlo),
                                      _mm256_mul_pd(eight::stepped(base, step, l.hi), whi));
        }
        channel[c] = modulatedBytes(texel, eight::kernelColor(in, l, kw, c), t.splitSpecular, specular);
    }
    return eight::packed(channel[0], channel[1], channel[2]);
}

// The span, eight pixels at a time: the depth test, w, (s, t), the texels, the colors, the write.
__attribute__((target("avx2"))) void texturedAvx2(const TexturedSpan& t, const SpanInput& in, int n,
                                                 std::uint32_t* stored, std::uint8_t* pixels, int roomAfter) {
    const Setup u = setUp(t, n);
    const __m256d one = _mm256_set1_pd(1.0);
    for (int k0 = 0; k0 < n; k0 += 8) {
        const eight::Lanes l = eight::lanes(k0, n);
        const __m256i pass = eight::depthTest(in, l, stored ? stored + k0 : nullptr);
        const int passed = _mm256_movemask_ps(_mm256_castsi256_ps(pass));
        if (!pixels || passed == 0) continue;
        // w = 1 / (1/w at k), in double, as exactTexcoord and numberAt take it.
        const __m256d wlo = _mm256_div_pd(one, eight::stepped(u.q0, u.qInc, l.lo));
        const __m256d whi = _mm256_div_pd(one, eight::stepped(u.q0, u.qInc, l.hi));
        __m256 s, tc;
        texcoords(u, l, wlo, whi, s, tc);
        alignas(32) std::int32_t column[8], row[8];
        texelsAt(t, s, tc, pass, passed, column, row);
        std::uint8_t* p = pixels + 3 * k0;
        // modulated, or decal: the texel's bytes are the pixel's
        const __m256i rgb = t.modulate ? modulated(t, in, l, wlo, whi, column, row, pass)
                                       : texelWords(*t.texture, column, row, pass);
        eight::writePixels(p, rgb, pass, passed, k0, n, roomAfter);
    }
}

#undef RS_AVX2

}  // namespace

bool texturedEightAtATime(const TexturedSpan& t, const SpanInput& in, int n, std::uint32_t* stored,
                          std::uint8_t* pixels, int roomAfter) {
    if (in.plane || !hasEightAtATime() || !t.texture || t.texture->columns <= 0 || t.texture->rows <= 0) return false;
    if (t.wrap == TextureWrap::notes || (t.stepping == TextureStepping::corrected && n > 1)) return false;
    texturedAvx2(t, in, n, stored, pixels, roomAfter);
    return true;
}

#else

bool texturedEightAtATime(const TexturedSpan&, const SpanInput&, int, std::uint32_t*, std::uint8_t*, int) {
    return false;
}

#endif

}  // namespace rs
