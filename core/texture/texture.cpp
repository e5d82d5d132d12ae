// core/texture/texture.cpp: reading txtr[c][r] at (s, t), nearest and bilinear.
#include "core/texture/texture.h"

#include <algorithm>
#include <cmath>

namespace rs {

glm::ivec2 notesTexel(float s, float t, int columns, int rows) {
    // (int)(s * C), (int)(t * R), truncated toward zero as C does; a product past int's range
    // (undefined in C) is held at +-2^30, far past the array either way, and NaN reads [0].
    auto truncated = [](double v) {
        if (!(v == v)) return 0;
        return int(std::clamp(std::trunc(v), -1073741824.0, 1073741824.0));
    };
    return glm::ivec2(truncated(double(s) * columns), truncated(double(t) * rows));
}

float repeatFraction(float s) {
    if (!std::isfinite(s)) return 0;
    float f = s - std::floor(s);
    return f < 1.0f ? f : 0.0f;  // (a tiny negative s gives 1 - tiny, which rounds to 1)
}

glm::vec3 sampleTexture(const Texture& texture, glm::vec2 st, TextureFilter filter, TextureWrap wrap) {
    if (texture.columns <= 0 || texture.rows <= 0) return glm::vec3(1);
    if (filter == TextureFilter::nearest || wrap == TextureWrap::notes) {  // (the notes read one texel)
        return texelColor(texture, nearestTexel(texture, st, wrap));
    }
    // Bilinear: the four texel centers around the point, each weighted by how near.
    int C = texture.columns, R = texture.rows;
    double u = texelCoordinate(st.x, C, wrap) - 0.5, v = texelCoordinate(st.y, R, wrap) - 0.5;
    double u0 = std::floor(u), v0 = std::floor(v);
    float a = float(u - u0), b = float(v - v0);  // how far past the lower texel center
    int c0 = wrapIndex(u0, C, wrap), c1 = wrapIndex(u0 + 1, C, wrap);
    int r0 = wrapIndex(v0, R, wrap), r1 = wrapIndex(v0 + 1, R, wrap);
    glm::vec3 low = texelColor(texture, {c0, r0}) * (1 - a) + texelColor(texture, {c1, r0}) * a;
    glm::vec3 high = texelColor(texture, {c0, r1}) * (1 - a) + texelColor(texture, {c1, r1}) * a;
    return low * (1 - b) + high * b;
}

Texture halved(const Texture& t) {
    Texture h;
    h.name = t.name;
    h.columns = std::max(1, t.columns / 2), h.rows = std::max(1, t.rows / 2);
    h.texels.resize(std::size_t(h.columns) * std::size_t(h.rows));
    int sc = t.columns > 1 ? 2 : 1, sr = t.rows > 1 ? 2 : 1;  // texels averaged along each side
    for (int r = 0; r < h.rows; ++r)
        for (int c = 0; c < h.columns; ++c) {
            glm::ivec3 sum(0);
            for (int j = 0; j < sr; ++j)
                for (int i = 0; i < sc; ++i) sum += glm::ivec3(t.texel(c * sc + i, r * sr + j));
            int n = sc * sr;
            h.texels[std::size_t(r) * std::size_t(h.columns) + std::size_t(c)] = glm::u8vec3((sum + n / 2) / n);
        }
    return h;
}

}  // namespace rs
