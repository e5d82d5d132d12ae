// core/texture/texture.h: texture(s, t), Topic 3's texture function.
//
// A bitmap texture is the notes' array txtr[c][r] of colors, C columns and R rows, and
// the notes read it as
//     Color3 texture(float s, float t) { return txtr[(int)(s * C)][(int)(t * R)]; }
// so texture(0.261, 0.783) on a 600 x 400 bitmap is txtr[156][313]. Row r = 0 is the
// bottom of the picture (t = 0), as a 24-bit BMP stores it and glTexImage2D reads it.
//
// Where the formula as printed fails, and what this file does instead:
//   - s = 1.0 exactly gives c = C, one past the last column (notesTexel shows it);
//     repeat reads the fraction 0 (column 0, as OpenGL's GL_REPEAT does), clamp reads
//     column C - 1.
//   - repeating (the notes: "it ignores the integral part and uses only the fractional
//     part", s = 2.67 reads 0.67, and so -0.25 reads 0.75) is s - floor(s)
//     (repeatFraction). The texel read is floor(s C) mod C, in double, as OpenGL wraps:
//     the same texel, without rounding the fraction first. Either way a float s carries
//     24 bits in all: at |s| = 2^k only 24 - k of them are left for the fraction (at 1e6,
//     steps of 1/16), and from 2^23 on none. Large coordinates read a few texels, or one.
// Filtering: nearest (GL_NEAREST, the notes' setTexture: the texel whose area holds
// (s C, t R)) or bilinear (GL_LINEAR: the four texels around (s C - 0.5, t R - 0.5),
// weighted by nearness). Wrap: repeat (GL_REPEAT) or clamp (GL_CLAMP_TO_EDGE), or notes:
// the formula as printed, for the lessons' "break it" switch: (int)(s * C) with no wrap,
// read from txtr[C][R] as C lays it out (element c R + r), so t = 1 reads the next
// column's bottom texel and s = 1 (or any s past 1, as a repeated face has) reads past the
// end of the array, undefined in C; here it reads magenta (kPastTheArray).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/type_precision.hpp>

namespace rs {

enum class TextureFilter { nearest, linear };
enum class TextureWrap { repeat, clamp, notes };

struct Texture {
    std::string name;
    int columns = 0;                 // C
    int rows = 0;                    // R
    std::vector<glm::u8vec3> texels; // txtr[c][r] at texels[r * C + c], r = 0 the bottom row

    glm::u8vec3 texel(int c, int r) const { return texels[std::size_t(r) * std::size_t(columns) + std::size_t(c)]; }
};

// The texel the notes' formula names, as printed: ((int)(s * C), (int)(t * R)), with no
// wrap and no check (s = 1 gives C; s < 0 gives a negative index).
glm::ivec2 notesTexel(float s, float t, int columns, int rows);

// What TextureWrap::notes reads at the notes' [c][r] (notesTexel): the texel at element
// c R + r of txtr[C][R], itself when both are in range; {-1, -1} past either end of the
// array (which texelColor shows as kPastTheArray).
inline glm::ivec2 notesArrayRead(glm::ivec2 cr, int C, int R) {
    long long k = (long long)cr.x * R + cr.y;
    if (k < 0 || k >= (long long)C * R) return {-1, -1};
    return {int(k / R), int(k % R)};
}
inline constexpr glm::vec3 kPastTheArray{1, 0, 1};

// The fractional part the notes repeat with: s - floor(s), in [0, 1) for every finite s
// (and 0 for infinities and NaN).
float repeatFraction(float s);

// One axis: the index of n that whole number i (a floor, in texels) falls in, wrapped.
// Repeat is i mod n, in integers where i fits them exactly (the same number fmod gives,
// at a fraction of its cost: the textured fast path takes it once a pixel).
// (A side that is a power of two, as most are, wraps with a mask: the same number.)
inline int wrapInteger(std::int64_t i, int n) {
    if ((n & (n - 1)) == 0) return int(i & (n - 1));
    std::int64_t m = i % n;
    return int(m < 0 ? m + n : m);
}
inline int wrapIndex(double i, int n, TextureWrap wrap) {
    if (wrap == TextureWrap::clamp) return int(std::clamp(i, 0.0, double(n - 1)));
    if (std::abs(i) < 4.5e15) return wrapInteger(std::int64_t(i), n);
    double m = std::fmod(i, double(n));
    return int(m < 0 ? m + n : m);
}

// Where coordinate s falls along one axis, in texels: s times n (clamped to the bitmap
// for clamp), in double, so that a fraction just below 1 never rounds up to n. Repeat
// wraps the texel index afterwards (floor(s n) mod n), as OpenGL does; that is the
// notes' fractional part times n, without rounding the fraction first.
inline double texelCoordinate(float s, int n, TextureWrap wrap) {
    if (!std::isfinite(s)) return 0;
    double f = wrap == TextureWrap::repeat ? double(s) : std::clamp(double(s), 0.0, 1.0);
    return f * n;
}

// The texel (c, r) that nearest filtering reads at (s, t), wrapped; always inside the
// bitmap (TextureWrap::notes: {-1, -1} past the array).
[[gnu::always_inline]] inline glm::ivec2 nearestTexel(const Texture& texture, glm::vec2 st, TextureWrap wrap) {
    int C = texture.columns, R = texture.rows;
    if (wrap == TextureWrap::notes) {  // as printed, in float, truncated: kept in int's range first
        glm::vec2 f = glm::clamp(st * glm::vec2(C, R), glm::vec2(-1e9f), glm::vec2(1e9f));
        if (!std::isfinite(f.x) || !std::isfinite(f.y)) return {-1, -1};
        return notesArrayRead(glm::ivec2(int(f.x), int(f.y)), C, R);
    }
    double c = texelCoordinate(st.x, C, wrap), r = texelCoordinate(st.y, R, wrap);
    if (std::abs(c) < 4.5e15 && std::abs(r) < 4.5e15) {
        // floor in integers (the truncation is exact, one less below zero); clamp's
        // coordinates are within 0..n, so the index is n - 1 at most.
        std::int64_t ic = std::int64_t(c), ir = std::int64_t(r);
        ic -= double(ic) > c;
        ir -= double(ir) > r;
        if (wrap == TextureWrap::clamp)
            return glm::ivec2(int(std::min<std::int64_t>(ic, C - 1)), int(std::min<std::int64_t>(ir, R - 1)));
        return glm::ivec2(wrapInteger(ic, C), wrapInteger(ir, R));
    }
    return glm::ivec2(wrapIndex(std::floor(c), C, wrap), wrapIndex(std::floor(r), R, wrap));
}

// A byte's value 0..255 as 0..1: float(i) / 255 for each, worked out when compiling (the
// same correctly rounded quotient as at run time).
inline constexpr std::array<float, 256> kByteToUnit = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[std::size_t(i)] = float(i) / 255.0f;
    return t;
}();

// Texel (c, r)'s color, 0..1 per channel.
// (Always inlined: the fast path reads one per pixel of a decal face.)
[[gnu::always_inline]] inline glm::vec3 texelColor(const Texture& texture, glm::ivec2 i) {
    if (i.x < 0) return kPastTheArray;
    glm::u8vec3 b = texture.texel(i.x, i.y);
    return {kByteToUnit[b.r], kByteToUnit[b.g], kByteToUnit[b.b]};
}

// The same texel as the bytes a pixel gets (toByte of texelColor: a byte over 255 rounds
// back to itself), for the decal fast path, which copies them.
[[gnu::always_inline]] inline glm::u8vec3 texelBytes(const Texture& texture, glm::ivec2 i) {
    if (i.x < 0) return glm::u8vec3(255, 0, 255);  // kPastTheArray
    return texture.texel(i.x, i.y);
}

// texture(s, t): the color read at (s, t), 0..1 per channel.
glm::vec3 sampleTexture(const Texture& texture, glm::vec2 st, TextureFilter filter, TextureWrap wrap);

// The texture at half the size each way, each texel the mean (rounded) of the 2 x 2 it
// replaces: one level of a mipmap. What minification needs (docs/failures.md): nearest
// on a level the size of the face on screen reads the mean of the texels under a pixel.
// A side of 1 stays 1 (its texels are averaged in pairs along the other side only).
Texture halved(const Texture& texture);

}  // namespace rs
