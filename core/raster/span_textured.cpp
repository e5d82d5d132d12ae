// core/raster/span_textured.cpp: textured spans eight pixels at a time (span_textured.h).
#include "core/raster/span_textured.h"

#include "core/raster/eight.h"

namespace rs {

#if defined(__x86_64__)

namespace {

// One axis's texel index at the eight pixels, from the float coordinate s: texelCoordinate
// (s n, or s clamped to 0..1 times n), floored, wrapped (repeat: a mask for a side that
// is a power of two, else each lane's wrapInteger; clamp: at most n - 1). False where a
// pixel that passed has s not finite or s n beyond the int32 range: the caller takes
// nearestTexel for those eight.
__attribute__((target("avx2"))) bool texelIndex(__m256 s, int size, TextureWrap wrap, __m256i pass, __m256i& index) {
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

__attribute__((target("avx2"))) void texturedAvx2(const TexturedSpan& t, const SpanInput& in, int n,
                                                 std::uint32_t* stored, std::uint8_t* pixels, int roomAfter) {
    const Texture& texture = *t.texture;
    const std::uint8_t* texels = reinterpret_cast<const std::uint8_t*>(texture.texels.data());
    const int C = texture.columns, R = texture.rows;
    const bool affine = t.stepping == TextureStepping::affine && n > 1;
    // Affine: between the exact (s, t) at the span's two ends (TexcoordStepper's a and b).
    const glm::dvec2 a = exactTexcoord(t.stq0, t.stqinc, 0), b = exactTexcoord(t.stq0, t.stqinc, n - 1);
    const __m256d q0 = _mm256_set1_pd(t.stq0.z), qInc = _mm256_set1_pd(t.stqinc.z), oneD = _mm256_set1_pd(1.0);
    const __m256d s0 = _mm256_set1_pd(t.stq0.x), sInc = _mm256_set1_pd(t.stqinc.x);
    const __m256d t0 = _mm256_set1_pd(t.stq0.y), tInc = _mm256_set1_pd(t.stqinc.y);
    const __m256d as = _mm256_set1_pd(a.x), at = _mm256_set1_pd(a.y);
    const __m256d bs = _mm256_set1_pd(b.x - a.x), bt = _mm256_set1_pd(b.y - a.y), last = _mm256_set1_pd(double(n - 1));
    const __m256 unit = _mm256_set1_ps(255.0f), oneF = _mm256_set1_ps(1.0f);
    for (int k0 = 0; k0 < n; k0 += 8) {
        const eight::Lanes l = eight::lanes(k0, n);
        const __m256i pass = eight::depthTest(in, l, stored ? stored + k0 : nullptr);
        if (!pixels) continue;
        const int passed = _mm256_movemask_ps(_mm256_castsi256_ps(pass));
        if (passed == 0) continue;
        // w = 1 / (1/w at k), in double, as exactTexcoord and numberAt take it.
        const __m256d wlo = _mm256_div_pd(oneD, eight::stepped(q0, qInc, l.lo));
        const __m256d whi = _mm256_div_pd(oneD, eight::stepped(q0, qInc, l.hi));
        // (s, t) in float, as texcoordAt gives them.
        __m256 s, tc;
        if (affine) {
            __m256d flo = _mm256_div_pd(l.lo, last), fhi = _mm256_div_pd(l.hi, last);
            s = eight::toFloat(_mm256_add_pd(as, _mm256_mul_pd(bs, flo)), _mm256_add_pd(as, _mm256_mul_pd(bs, fhi)));
            tc = eight::toFloat(_mm256_add_pd(at, _mm256_mul_pd(bt, flo)), _mm256_add_pd(at, _mm256_mul_pd(bt, fhi)));
        } else {
            s = eight::toFloat(_mm256_mul_pd(eight::stepped(s0, sInc, l.lo), wlo),
                               _mm256_mul_pd(eight::stepped(s0, sInc, l.hi), whi));
            tc = eight::toFloat(_mm256_mul_pd(eight::stepped(t0, tInc, l.lo), wlo),
                                _mm256_mul_pd(eight::stepped(t0, tInc, l.hi), whi));
        }
        // Each passing pixel's texel: its column and row, eight at once or (rarely) one by one.
        alignas(32) std::int32_t column[8], row[8];
        __m256i ci, ri;
        if (texelIndex(s, C, t.wrap, pass, ci) && texelIndex(tc, R, t.wrap, pass, ri)) {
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
        std::uint8_t* p = pixels + 3 * k0;
        if (!t.modulate) {  // decal: the texel's bytes are the pixel's
            for (int m = passed; m != 0; m &= m - 1) {
                int i = __builtin_ctz(unsigned(m));
                const std::uint8_t* from = texels + 3 * (std::size_t(row[i]) * std::size_t(C) + std::size_t(column[i]));
                p[3 * i] = from[0], p[3 * i + 1] = from[1], p[3 * i + 2] = from[2];
            }
            continue;
        }
        // Modulate: texelColor (each byte / 255) times the kernel's color ...
        alignas(32) std::int32_t red[8] = {}, green[8] = {}, blue[8] = {};
        for (int m = passed; m != 0; m &= m - 1) {
            int i = __builtin_ctz(unsigned(m));
            const std::uint8_t* from = texels + 3 * (std::size_t(row[i]) * std::size_t(C) + std::size_t(column[i]));
            red[i] = from[0], green[i] = from[1], blue[i] = from[2];
        }
        const __m256 kw = eight::kernelW(in, l);
        __m256i channel[3];
        const std::int32_t* bytes[3] = {red, green, blue};
        for (int c = 0; c < 3; ++c) {
            __m256 texel = _mm256_div_ps(_mm256_cvtepi32_ps(_mm256_load_si256(reinterpret_cast<const __m256i*>(bytes[c]))), unit);
            __m256 color = _mm256_mul_ps(texel, eight::kernelColor(in, l, kw, c));
            if (t.splitSpecular) {
                // ... plus the specular part (0 where the pass does not carry it), at most 1:
                // glm::min(x, 1) is (1 < x ? 1 : x), _mm256_min_ps(1, x).
                __m256 specular = _mm256_setzero_ps();
                if (t.hasSpecular) {
                    const __m256d base = _mm256_set1_pd(t.specular0[c]), step = _mm256_set1_pd(t.specularInc[c]);
                    specular = eight::toFloat(_mm256_mul_pd(eight::stepped(base, step, l.lo), wlo),
                                              _mm256_mul_pd(eight::stepped(base, step, l.hi), whi));
                }
                color = _mm256_min_ps(oneF, _mm256_add_ps(color, specular));
            }
            channel[c] = eight::bytesOf(color);
        }
        eight::writePixels(p, eight::packed(channel[0], channel[1], channel[2]), pass, passed, k0, n, roomAfter);
    }
}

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
