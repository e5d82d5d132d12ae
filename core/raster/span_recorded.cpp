// core/raster/span_recorded.cpp: a recording's run of pixels, eight at a time (span_recorded.h).
#include "core/raster/span_recorded.h"

#include <algorithm>
#include <cstring>

#include "core/raster/eight_texels.h"
#include "core/record/sink.h"

namespace rs {

// A pixel record's bytes, as the per-pixel loop writes its fields (tiler.h): four int32,
// built in registers (pixelRecords). y and the flags share bytes 2 and 3, y in the low 13
// bits (GCC lays bit-fields out from the lowest bit on x86-64).
static_assert(offsetof(PixelRecord, oldColor) == 4 && offsetof(PixelRecord, newColor) == 7 &&
              offsetof(PixelRecord, depth24) == 10 && offsetof(PixelRecord, oldDepth24) == 13 &&
              sizeof(PixelRecord) == 16);

#if defined(__x86_64__)

namespace {

using namespace eight;

#define RS_AVX2 __attribute__((target("avx2"), always_inline)) inline

// The fragment record's numbers, a column of eight pixels each: the values, then the
// color part (shaded, specular, texture(s, t), the texel's column and row as two int16).
constexpr int kColumns = kMaxSlotNumbers + 10;
constexpr int kBlocks = (kColumns + 7) / 8;

// What one group of eight pixels found, lane by lane, for their records.
struct Group {
    alignas(32) std::int32_t column[8], row[8];  // the texel read (decal, modulated)
    alignas(32) float side[kBlocks * 8][8];     // the fragment records' columns
};

// The values at the eight pixels as valuesAt divides them: (start + k inc) w, then to
// float; (s, t) stepped affine as texcoordAt steps it.
RS_AVX2 void valuesOf(const RecordedSpan& r, const Lanes& l, __m256d wlo, __m256d whi, __m256 s, __m256 t, Group& g) {
    for (int i = 0; i < r.numbers; ++i) {
        const __m256d a = _mm256_set1_pd(r.start[i]), b = _mm256_set1_pd(r.inc[i]);
        _mm256_store_ps(g.side[i], toFloat(_mm256_mul_pd(stepped(a, b, l.lo), wlo), _mm256_mul_pd(stepped(a, b, l.hi), whi)));
    }
    if (r.affine) {
        _mm256_store_ps(g.side[r.texcoordAt], s);
        _mm256_store_ps(g.side[r.texcoordAt + 1], t);
    }
}

// Row i of a transposed block, where pixel i is in the group (i < m).
RS_AVX2 void putRow(std::byte* to, std::size_t stride, int m, int i, __m256 row) {
    if (i < m) _mm256_storeu_ps(reinterpret_cast<float*>(to + std::size_t(i) * stride), row);
}

// Eight columns of eight pixels turned into eight pixels of eight numbers each, and pixel
// i's stored at to + i stride (the first m pixels). (Each step named, so that it all
// stays in registers.)
RS_AVX2 void transposeInto(const float (*column)[8], std::byte* to, std::size_t stride, int m) {
    const __m256 c0 = _mm256_load_ps(column[0]), c1 = _mm256_load_ps(column[1]), c2 = _mm256_load_ps(column[2]),
                 c3 = _mm256_load_ps(column[3]), c4 = _mm256_load_ps(column[4]), c5 = _mm256_load_ps(column[5]),
                 c6 = _mm256_load_ps(column[6]), c7 = _mm256_load_ps(column[7]);
    // pairs of columns, interleaved: a0 = c0[0] c1[0] c0[1] c1[1] | c0[4] c1[4] c0[5] c1[5], ...
    const __m256 a0 = _mm256_unpacklo_ps(c0, c1), a1 = _mm256_unpackhi_ps(c0, c1);
    const __m256 a2 = _mm256_unpacklo_ps(c2, c3), a3 = _mm256_unpackhi_ps(c2, c3);
    const __m256 a4 = _mm256_unpacklo_ps(c4, c5), a5 = _mm256_unpackhi_ps(c4, c5);
    const __m256 a6 = _mm256_unpacklo_ps(c6, c7), a7 = _mm256_unpackhi_ps(c6, c7);
    // four columns of one pixel: b0 = pixel 0's c0..c3 | pixel 4's, b1 pixel 1 (5), ...
    const __m256 b0 = _mm256_shuffle_ps(a0, a2, _MM_SHUFFLE(1, 0, 1, 0)), b1 = _mm256_shuffle_ps(a0, a2, _MM_SHUFFLE(3, 2, 3, 2));
    const __m256 b2 = _mm256_shuffle_ps(a1, a3, _MM_SHUFFLE(1, 0, 1, 0)), b3 = _mm256_shuffle_ps(a1, a3, _MM_SHUFFLE(3, 2, 3, 2));
    const __m256 b4 = _mm256_shuffle_ps(a4, a6, _MM_SHUFFLE(1, 0, 1, 0)), b5 = _mm256_shuffle_ps(a4, a6, _MM_SHUFFLE(3, 2, 3, 2));
    const __m256 b6 = _mm256_shuffle_ps(a5, a7, _MM_SHUFFLE(1, 0, 1, 0)), b7 = _mm256_shuffle_ps(a5, a7, _MM_SHUFFLE(3, 2, 3, 2));
    putRow(to, stride, m, 0, _mm256_permute2f128_ps(b0, b4, 0x20));
    putRow(to, stride, m, 1, _mm256_permute2f128_ps(b1, b5, 0x20));
    putRow(to, stride, m, 2, _mm256_permute2f128_ps(b2, b6, 0x20));
    putRow(to, stride, m, 3, _mm256_permute2f128_ps(b3, b7, 0x20));
    putRow(to, stride, m, 4, _mm256_permute2f128_ps(b0, b4, 0x31));
    putRow(to, stride, m, 5, _mm256_permute2f128_ps(b1, b5, 0x31));
    putRow(to, stride, m, 6, _mm256_permute2f128_ps(b2, b6, 0x31));
    putRow(to, stride, m, 7, _mm256_permute2f128_ps(b3, b7, 0x31));
}

// The eight pixels' bytes before the write, as one int32 a pixel (r | g << 8 | b << 16):
// the 24 bytes read in two pieces of 16 where eight pixels fit in the row, else pixel by
// pixel.
RS_AVX2 __m256i spreadColors(const std::uint8_t* from) {
    // Pixels 0..3 are bytes 0..11 of the first piece; pixels 4..7 bytes 4..15 of the second (8..23).
    const __m256i spread = _mm256_setr_epi8(0, 1, 2, -1, 3, 4, 5, -1, 6, 7, 8, -1, 9, 10, 11, -1,  //
                                            4, 5, 6, -1, 7, 8, 9, -1, 10, 11, 12, -1, 13, 14, 15, -1);
    const __m256i pieces = _mm256_set_m128i(_mm_loadu_si128(reinterpret_cast<const __m128i*>(from + 8)),
                                            _mm_loadu_si128(reinterpret_cast<const __m128i*>(from)));
    return _mm256_shuffle_epi8(pieces, spread);
}
RS_AVX2 __m256i colorsBefore(const std::uint8_t* p, int m, bool whole) {
    if (whole) return spreadColors(p);
    alignas(16) std::uint8_t bytes[32] = {};
    for (int i = 0; i < 3 * m; ++i) bytes[i] = p[i];
    return spreadColors(bytes);
}

// The eight pixels' bytes after the write (now: the new color where the depth test passed,
// the old elsewhere, as one int32 a pixel), all 24 stored, where eight pixels fit in the
// row and colorsBefore read all 24 (a row is one thread's): no read again, no blend.
RS_AVX2 void putColors(std::uint8_t* p, __m256i now) {
    // Each 128-bit lane's four pixels r g b 0 packed to their 12 bytes, then 4 zeros.
    const __m256i pack = _mm256_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1,  //
                                          0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
    const __m256i bytes = _mm256_shuffle_epi8(now, pack);
    const __m128i lo = _mm256_castsi256_si128(bytes), hi = _mm256_extracti128_si256(bytes, 1);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm_or_si128(lo, _mm_slli_si128(hi, 12)));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(p + 16), _mm_srli_si128(hi, 4));
}

// The eight pixel records, as the one-pixel loop writes their fields (tiler.h): four int32
// a pixel built eight at a time (x | y << 16 | flags << 29; the old color and the new red;
// the new green and blue and the depth's low two bytes; the depth's top byte and the old
// depth), turned into two records a register, and the first m stored in order.
RS_AVX2 void pixelRecords(const RecordedSpan& r, const Lanes& l, __m256i pass, __m256i before, __m256i now,
                          __m256i depth, __m256i stored, bool depths, int m, PixelRecord* records) {
    const __m256i twoBytes = _mm256_set1_epi32(0xffff);
    const __m256i flags = _mm256_and_si256(pass, _mm256_set1_epi32(kPixelWritten | (depths ? kDepthWritten : 0)));
    const __m256i w0 = _mm256_or_si256(_mm256_and_si256(_mm256_add_epi32(_mm256_set1_epi32(r.x0), l.k), twoBytes),
                                       _mm256_or_si256(_mm256_set1_epi32(int(std::uint32_t(r.y) << 16)),
                                                       _mm256_slli_epi32(flags, 29)));
    const __m256i w1 = _mm256_or_si256(before, _mm256_slli_epi32(now, 24));
    const __m256i w2 = _mm256_or_si256(_mm256_srli_epi32(now, 8), _mm256_slli_epi32(depth, 16));
    const __m256i w3 = _mm256_or_si256(_mm256_srli_epi32(depth, 16), _mm256_slli_epi32(stored, 8));
    const __m256i t0 = _mm256_unpacklo_epi32(w0, w1), t1 = _mm256_unpackhi_epi32(w0, w1);
    const __m256i t2 = _mm256_unpacklo_epi32(w2, w3), t3 = _mm256_unpackhi_epi32(w2, w3);
    // Pixel i's four int32, in the halves: pixels 0 and 4, 1 and 5, 2 and 6, 3 and 7.
    const __m256i p04 = _mm256_unpacklo_epi64(t0, t2), p15 = _mm256_unpackhi_epi64(t0, t2);
    const __m256i p26 = _mm256_unpacklo_epi64(t1, t3), p37 = _mm256_unpackhi_epi64(t1, t3);
    // Pixels 0 and 1 in one register, 2 and 3, 4 and 5, 6 and 7.
    const __m256i p01 = _mm256_permute2x128_si256(p04, p15, 0x20), p23 = _mm256_permute2x128_si256(p26, p37, 0x20);
    const __m256i p45 = _mm256_permute2x128_si256(p04, p15, 0x31), p67 = _mm256_permute2x128_si256(p26, p37, 0x31);
    auto* to = reinterpret_cast<__m256i*>(records);
    if (m == 8) {
        _mm256_storeu_si256(to, p01), _mm256_storeu_si256(to + 1, p23);
        _mm256_storeu_si256(to + 2, p45), _mm256_storeu_si256(to + 3, p67);
        return;
    }
    // The first m: the pairs, then the one left over (its register's low half).
    const __m256i pairs[4] = {p01, p23, p45, p67};
    for (int i = 0; i + 2 <= m; i += 2) _mm256_storeu_si256(to + i / 2, pairs[i / 2]);
    if (m & 1) _mm_storeu_si128(reinterpret_cast<__m128i*>(records + (m - 1)), _mm256_castsi256_si128(pairs[m / 2]));
}

// The eight fragment records (sideBytes each), their columns turned to rows and stored 32
// bytes at a time, the last block first: its store runs past the record's end into the
// next record's first block, which is written after it (and past the group's last into
// the next group's first, or the run's slack: kRunSlack, record/sink.h).
RS_AVX2 void fragmentRecords(const Group& g, int m, std::byte* sides, std::size_t sideBytes) {
    const int blocks = int((sideBytes + 31) / 32);
    for (int b = blocks - 1; b >= 0; --b) transposeInto(g.side + 8 * b, sides + 32 * b, sideBytes, m);
}

// The color part's columns, after the values: shaded, specular, texture(s, t), the texel.
// Those the same at every pixel of the run (a flat face's shaded color and specular part,
// an untextured face's texture and texel) are written once, before its first group
// (constantColorPart); the rest for each group (colorPart).
template <RecordedSpan::Kind K>
constexpr bool kTextured = K == RecordedSpan::decal || K == RecordedSpan::modulated;
template <RecordedSpan::Kind K>
constexpr bool kKernelColor = K == RecordedSpan::gouraud || K == RecordedSpan::modulated;

template <RecordedSpan::Kind K>
RS_AVX2 bool specularCarried(const RecordedSpan& r) {
    return K == RecordedSpan::modulated && r.splitSpecular && r.specularAt >= 0;
}

template <RecordedSpan::Kind K>
RS_AVX2 void constantColorPart(const RecordedSpan& r, Group& g) {
    const int n = r.numbers;
    const bool flatParts = K == RecordedSpan::oneColor || (K == RecordedSpan::decal && r.flatShading);
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) {
        if (!kKernelColor<K>) _mm256_store_ps(g.side[n + c], _mm256_set1_ps(flatParts ? r.flatColor[c] : 0.0f));
        if (!specularCarried<K>(r)) _mm256_store_ps(g.side[n + 3 + c], _mm256_set1_ps(flatParts ? r.flatSpecular[c] : 0.0f));
        if (!kTextured<K>) _mm256_store_ps(g.side[n + 6 + c], _mm256_setzero_ps());
    }
    // the texel [c][r] as two int16 (glm::i16vec2): -1, -1 where none is read
    if (!kTextured<K>) _mm256_store_si256(reinterpret_cast<__m256i*>(g.side[n + 9]), _mm256_set1_epi32(-1));
}

template <RecordedSpan::Kind K>
RS_AVX2 void colorPart(const RecordedSpan& r, const __m256 kc[3], const __m256 texture[3], Group& g) {
    const int n = r.numbers;
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) {
        if (kKernelColor<K>) _mm256_store_ps(g.side[n + c], kc[c]);
        if (specularCarried<K>(r)) _mm256_store_ps(g.side[n + 3 + c], _mm256_load_ps(g.side[r.specularAt + c]));
        if (kTextured<K>) _mm256_store_ps(g.side[n + 6 + c], texture[c]);
    }
    if (kTextured<K>) {
        const __m256i low = _mm256_set1_epi32(0xffff);
        _mm256_store_si256(reinterpret_cast<__m256i*>(g.side[n + 9]),
                           _mm256_or_si256(_mm256_and_si256(_mm256_load_si256(reinterpret_cast<const __m256i*>(g.column)), low),
                                           _mm256_slli_epi32(_mm256_load_si256(reinterpret_cast<const __m256i*>(g.row)), 16)));
    }
}

// The run, eight pixels at a time: the depth test; w, (s, t) and the texels; the colors
// and the write; the values and the color part; then each pixel's records in order.
template <RecordedSpan::Kind K, bool Sides>
__attribute__((target("avx2"))) void recordAvx2(const RecordedSpan& r, int kBegin, int kEnd, std::uint32_t* stored,
                                               std::uint8_t* pixels, int roomAfter, PixelRecord* records,
                                               std::byte* sides, std::size_t sideBytes) {
    const SpanInput& in = *r.kernel;
    constexpr bool textured = kTextured<K>;
    const bool carried = specularCarried<K>(r);  // (the specular part kept apart, a slot)
    const bool needValues = Sides || carried;
    const Setup u = setUp(r.textured, r.count);
    const __m256d one = _mm256_set1_pd(1.0);
    const __m256i flat = _mm256_set1_epi32(int(r.flat[0]) | int(r.flat[1]) << 8 | int(r.flat[2]) << 16);
    Group g;
    // (The last block's columns past the record's: zeros, written into the slack.)
    for (std::size_t c = sideBytes / 4; c < (sideBytes + 31) / 32 * 8; ++c) _mm256_store_ps(g.side[c], _mm256_setzero_ps());
    if constexpr (Sides) constantColorPart<K>(r, g);
    for (int k0 = kBegin; k0 < kEnd; k0 += 8) {
        const Lanes l = lanes(k0, kEnd);
        const int m = std::min(8, kEnd - k0);
        __m256i depth, old;
        const __m256i pass = depthTest(in, l, stored ? stored + k0 : nullptr, depth, old);
        const int passed = _mm256_movemask_ps(_mm256_castsi256_ps(pass));
        std::uint8_t* p = pixels ? pixels + 3 * k0 : nullptr;
        __m256i before = _mm256_setzero_si256(), rgb = _mm256_setzero_si256(), now = _mm256_setzero_si256();
        if (p) {
            const bool whole = k0 + 8 <= r.count + roomAfter;  // eight pixels' bytes in the row
            before = colorsBefore(p, m, whole);
            if (!Sides && passed == 0) {
                // No pixel passed and no fragment record is kept: the colors are not needed
                // (each record's new color is its old one), as the fast path skips them.
                now = before;
            } else {
                // w = 1 / (1/w at k), in double, as valuesAt and exactTexcoord take it.
                __m256d wlo = one, whi = one;
                if (textured || needValues) {
                    wlo = _mm256_div_pd(one, stepped(_mm256_set1_pd(r.q0), _mm256_set1_pd(r.qInc), l.lo));
                    whi = _mm256_div_pd(one, stepped(_mm256_set1_pd(r.q0), _mm256_set1_pd(r.qInc), l.hi));
                }
                __m256 s = _mm256_setzero_ps(), t = _mm256_setzero_ps();
                if (textured || r.affine) texcoords(u, l, wlo, whi, s, t);
                if (needValues) valuesOf(r, l, wlo, whi, s, t, g);
                // The kernel's color (Gouraud, and modulated: c before the texture).
                __m256 kc[3] = {_mm256_setzero_ps(), _mm256_setzero_ps(), _mm256_setzero_ps()};
                if constexpr (K == RecordedSpan::gouraud || K == RecordedSpan::modulated) {
                    const __m256 kw = kernelW(in, l);
#pragma GCC unroll 3
                    for (int c = 0; c < 3; ++c) kc[c] = kernelColor(in, l, kw, c);
                }
                // The texels (every pixel's: the fragment step runs whether or not the depth
                // test passed), each channel's bytes as int32.
                __m256i texel[3] = {_mm256_setzero_si256(), _mm256_setzero_si256(), _mm256_setzero_si256()};
                __m256 texture[3] = {_mm256_setzero_ps(), _mm256_setzero_ps(), _mm256_setzero_ps()};
                if constexpr (textured) {
                    texelsAt(r.textured, s, t, l.valid, (1 << m) - 1, g.column, g.row);
                    // (each texel's three bytes as one int32, the eight in one register)
                    const __m256i bytes = texelWords(*r.textured.texture, g.column, g.row, l.valid);
                    const __m256i byte = _mm256_set1_epi32(0xff);
#pragma GCC unroll 3
                    for (int c = 0; c < 3; ++c) texel[c] = _mm256_and_si256(_mm256_srli_epi32(bytes, 8 * c), byte);
                    rgb = bytes;  // decal: the texel's bytes are the pixel's
                    // texelColor (divided once, for the color and the record)
                    if (K == RecordedSpan::modulated || Sides) {
#pragma GCC unroll 3
                        for (int c = 0; c < 3; ++c) texture[c] = texelUnit(texel[c]);
                    }
                }
                if constexpr (K == RecordedSpan::oneColor) {
                    rgb = flat;
                } else if constexpr (K == RecordedSpan::gouraud) {
                    rgb = packed(bytesOf(kc[0]), bytesOf(kc[1]), bytesOf(kc[2]));
                } else if constexpr (K == RecordedSpan::modulated) {
                    __m256i channel[3];
#pragma GCC unroll 3
                    for (int c = 0; c < 3; ++c) {
                        const __m256 specular =
                            carried ? _mm256_load_ps(g.side[r.specularAt + c]) : _mm256_setzero_ps();
                        channel[c] = modulatedBytes(texture[c], kc[c], r.splitSpecular, specular);
                    }
                    rgb = packed(channel[0], channel[1], channel[2]);
                }
                now = _mm256_blendv_epi8(before, rgb, pass);  // the old color where the test failed
                if (whole) {
                    if (passed) putColors(p, now);
                } else if (passed) {
                    writePixels(p, rgb, pass, passed, k0, r.count, roomAfter);
                }
                if constexpr (Sides) colorPart<K>(r, kc, texture, g);
            }
        }
        pixelRecords(r, l, pass, before, now, depth, old, stored != nullptr, m, records + (k0 - kBegin));
        if constexpr (Sides) fragmentRecords(g, m, sides + std::size_t(k0 - kBegin) * sideBytes, sideBytes);
    }
}

#undef RS_AVX2

}  // namespace

void recordEightAtATime(const RecordedSpan& r, int kBegin, int kEnd, std::uint32_t* stored, std::uint8_t* pixels,
                        int roomAfter, PixelRecord* records, std::byte* sides, std::size_t sideBytes) {
    // (One loop for each kind of face, with fragment records or without.)
    auto run = [&]<RecordedSpan::Kind K>() {
        if (sideBytes) recordAvx2<K, true>(r, kBegin, kEnd, stored, pixels, roomAfter, records, sides, sideBytes);
        else recordAvx2<K, false>(r, kBegin, kEnd, stored, pixels, roomAfter, records, sides, sideBytes);
    };
    switch (r.kind) {
        case RecordedSpan::depthOnly: run.template operator()<RecordedSpan::depthOnly>(); break;
        case RecordedSpan::oneColor: run.template operator()<RecordedSpan::oneColor>(); break;
        case RecordedSpan::gouraud: run.template operator()<RecordedSpan::gouraud>(); break;
        case RecordedSpan::decal: run.template operator()<RecordedSpan::decal>(); break;
        case RecordedSpan::modulated: run.template operator()<RecordedSpan::modulated>(); break;
    }
}

#else

void recordEightAtATime(const RecordedSpan&, int, int, std::uint32_t*, std::uint8_t*, int, PixelRecord*, std::byte*,
                        std::size_t) {}

#endif

}  // namespace rs
