// The fast path's span kernel, eight pixels at a time (AVX2), against the per-pixel
// arithmetic it must equal, bit for bit: depthAt, the GL_LESS test, wAt, colorAt and
// byteValue (span_kernel.h, image.h), one pixel at a time. Random spans, with the edges
// where the two could part: spans of every length around a multiple of eight, tails at
// the row's end, colors far outside 0..1 and NaN, 1/w crossing 0 (w huge and negative),
// depths beyond the 24-bit range. (Never 1/w exactly 0: the one-pixel form would divide
// by zero, which the sanitizers' build reports.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/raster/span_kernel.h"
#include "core/raster/span_textured.h"

namespace rs {
namespace {

// The per-pixel definition: what every pixel k of the span must become.
void onePixelAtATime(SpanFill fill, const SpanInput& in, int n, std::uint32_t* stored, std::uint8_t* pixels,
                     const std::uint8_t* flat) {
    for (int k = 0; k < n; ++k) {
        std::int32_t d = depthAt(in, k);
        if (stored) {
            if (!(d < std::int32_t(stored[k]))) continue;
            stored[k] = std::uint32_t(d);
        }
        if (fill == SpanFill::depthOnly || !pixels) continue;
        std::uint8_t* p = pixels + 3 * k;
        if (fill == SpanFill::gouraud) {
            float w = wAt(in, k);
            for (int c = 0; c < 3; ++c) p[c] = std::uint8_t(byteValue(colorAt(in, c, k, w)));
        } else {
            p[0] = flat[0], p[1] = flat[1], p[2] = flat[2];
        }
    }
}

struct Row {
    std::vector<std::uint32_t> depth;
    std::vector<std::uint8_t> pixels;
};

TEST(SpanKernel, EightAtATimeEqualsOnePixelAtATime) {
    if (!hasEightAtATime()) GTEST_SKIP() << "this processor has no AVX2";
    std::mt19937 random(20261222);
    std::uniform_real_distribution<float> unit(0, 1), wide(-3, 3);
    std::uniform_int_distribution<std::uint32_t> depthBits(0, (1u << 24) - 1);
    std::uniform_int_distribution<int> byte(0, 255);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    int differing = 0, spans = 0;
    for (int trial = 0; trial < 6000; ++trial) {
        const SpanFill fill = SpanFill(trial % 3);
        const int n = 1 + int(random() % 70);
        const int roomAfter = int(random() % 12);
        const int before = int(random() % 5);  // pixels of the row before the span
        SpanInput in;
        in.depth = double(unit(random)) * 16777215.0 + 0.5;
        in.depthInc = double(wide(random)) * (trial % 5 == 0 ? 1e6 : 3000.0);  // some run past 0 and 2^24
        in.q = 0.2f + unit(random) * 2;
        in.qInc = wide(random) * (trial % 4 == 0 ? 0.05f : 0.005f);  // some cross 1/w = 0: w infinite, negative
        for (int c = 0; c < 3; ++c) {
            in.c[c] = wide(random) * in.q;
            in.cInc[c] = wide(random) * 0.05f;
        }
        if (trial % 97 == 0) in.c[trial % 3] = nan;
        if (trial % 83 == 0) in.cInc[1] = inf;               // inf * w, inf - inf
        const std::uint8_t flat[3] = {std::uint8_t(byte(random)), std::uint8_t(byte(random)), std::uint8_t(byte(random))};
        const bool depthTest = trial % 7 != 0, withColor = fill != SpanFill::depthOnly && trial % 11 != 0;
        // The row: `before` pixels, the span, roomAfter pixels; then guard bytes the
        // kernel must never touch.
        const int width = before + n + roomAfter, guard = 64;
        Row a;
        a.depth.resize(std::size_t(width + guard));
        a.pixels.resize(std::size_t(3 * (width + guard)));
        for (auto& d : a.depth) d = depthBits(random);
        for (auto& p : a.pixels) p = std::uint8_t(byte(random));
        Row b = a;
        auto run = [&](Row& r, bool eight) {
            std::uint32_t* stored = depthTest ? r.depth.data() + before : nullptr;
            std::uint8_t* pixels = withColor ? r.pixels.data() + 3 * before : nullptr;
            if (eight) return spanEightAtATime(fill, in, n, stored, pixels, flat, roomAfter);
            onePixelAtATime(fill, in, n, stored, pixels, flat);
            return true;
        };
        ASSERT_TRUE(run(a, true));
        run(b, false);
        ++spans;
        if (a.depth != b.depth || a.pixels != b.pixels) {
            if (differing < 5)
                ADD_FAILURE() << "trial " << trial << ": n " << n << ", fill " << int(fill) << ", room after " << roomAfter
                              << ": depths " << (a.depth == b.depth ? "equal" : "differ") << ", pixels "
                              << (a.pixels == b.pixels ? "equal" : "differ");
            ++differing;
        }
    }
    EXPECT_EQ(differing, 0) << "of " << spans << " spans";
}

// The textured spans' definition, one pixel at a time: (s, t) as TexcoordStepper steps
// them, the texel nearestTexel finds there; decal, its bytes; modulate, texelColor times
// the kernel's color, plus the specular part (numberAt's division) kept apart, at most 1.
void texturedOnePixelAtATime(const TexturedSpan& t, const SpanInput& in, int n, std::uint32_t* stored,
                             std::uint8_t* pixels) {
    TexcoordStepper st;
    st.stq0 = t.stq0, st.stqinc = t.stqinc, st.n = n, st.stepping = t.stepping;
    for (int k = 0; k < n; ++k) {
        std::int32_t d = depthAt(in, k);
        if (stored) {
            if (!(d < std::int32_t(stored[k]))) continue;
            stored[k] = std::uint32_t(d);
        }
        glm::ivec2 texel = nearestTexel(*t.texture, glm::vec2(st.at(k)), t.wrap);
        std::uint8_t* p = pixels + 3 * k;
        if (!t.modulate) {
            glm::u8vec3 b = texelBytes(*t.texture, texel);
            p[0] = b.r, p[1] = b.g, p[2] = b.b;
            continue;
        }
        float w = wAt(in, k);
        glm::vec3 color(colorAt(in, 0, k, w), colorAt(in, 1, k, w), colorAt(in, 2, k, w));
        glm::vec3 c = texelColor(*t.texture, texel) * color;
        if (t.splitSpecular) {
            glm::vec3 specular(0);
            double dk = double(k), wd = 1.0 / (t.stq0.z + dk * t.stqinc.z);
            if (t.hasSpecular)
                for (int i = 0; i < 3; ++i) specular[i] = float((t.specular0[i] + dk * t.specularInc[i]) * wd);
            c = glm::min(c + specular, glm::vec3(1));
        }
        p[0] = toByte(c.r), p[1] = toByte(c.g), p[2] = toByte(c.b);
    }
}

Texture randomTexture(int columns, int rows, std::mt19937& random) {
    Texture t;
    t.columns = columns, t.rows = rows;
    t.texels.resize(std::size_t(columns) * std::size_t(rows));
    for (auto& texel : t.texels) texel = glm::u8vec3(random() % 256, random() % 256, random() % 256);
    return t;
}

TEST(SpanKernel, TexturedEightAtATimeEqualsOnePixelAtATime) {
    if (!hasEightAtATime()) GTEST_SKIP() << "this processor has no AVX2";
    std::mt19937 random(722);
    std::uniform_real_distribution<double> unit(0, 1), wide(-1, 1);
    std::vector<Texture> textures;
    for (glm::ivec2 size : {glm::ivec2(64, 64), glm::ivec2(512, 512), glm::ivec2(3, 5), glm::ivec2(600, 1), glm::ivec2(1, 1)})
        textures.push_back(randomTexture(size.x, size.y, random));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    int differing = 0, taken = 0;
    for (int trial = 0; trial < 6000; ++trial) {
        TexturedSpan t;
        t.texture = &textures[std::size_t(trial) % textures.size()];
        t.wrap = trial % 3 == 0 ? TextureWrap::clamp : TextureWrap::repeat;
        t.stepping = trial % 4 == 0 ? TextureStepping::affine : TextureStepping::hyperbolic;
        t.modulate = trial % 2 == 1;
        t.splitSpecular = trial % 5 < 3;
        t.hasSpecular = trial % 5 != 1;
        const int n = 1 + int(random() % 70), roomAfter = int(random() % 12);
        // (s/w, t/w, 1/w): 1/w from head-on to grazing (some cross 0: w infinite or negative),
        // coordinates within a few repeats, or far (beyond the int32 range: one by one).
        double q = 0.1 + unit(random) * 2, scale = trial % 9 == 1 ? 1e9 : trial % 9 == 2 ? 40.0 : 3.0;
        t.stq0 = glm::dvec3(wide(random) * scale * q, wide(random) * scale * q, q);
        t.stqinc = glm::dvec3(wide(random) * 0.2 * q, wide(random) * 0.2 * q, wide(random) * (trial % 6 == 0 ? 0.05 : 0.004));
        if (trial % 101 == 0) t.stq0.x = nan;
        for (int i = 0; i < 3; ++i) t.specular0[i] = unit(random) * q, t.specularInc[i] = wide(random) * 0.02;
        SpanInput in;
        in.depth = unit(random) * 16777215.0 + 0.5;
        in.depthInc = wide(random) * 3000.0;
        in.q = float(q), in.qInc = float(t.stqinc.z);
        for (int c = 0; c < 3; ++c) in.c[c] = float(unit(random) * 1.2 * q), in.cInc[c] = float(wide(random) * 0.01);
        const bool depthTest = trial % 7 != 0;
        const int before = int(random() % 5), width = before + n + roomAfter, guard = 64;
        Row a;
        a.depth.resize(std::size_t(width + guard));
        a.pixels.resize(std::size_t(3 * (width + guard)));
        for (auto& d : a.depth) d = std::uint32_t(random() % (1u << 24));
        for (auto& p : a.pixels) p = std::uint8_t(random() % 256);
        Row b = a;
        std::uint32_t* storedA = depthTest ? a.depth.data() + before : nullptr;
        std::uint32_t* storedB = depthTest ? b.depth.data() + before : nullptr;
        ASSERT_TRUE(texturedEightAtATime(t, in, n, storedA, a.pixels.data() + 3 * before, roomAfter));
        texturedOnePixelAtATime(t, in, n, storedB, b.pixels.data() + 3 * before);
        ++taken;
        if ((a.depth != b.depth || a.pixels != b.pixels) && ++differing <= 5)
            ADD_FAILURE() << "trial " << trial << ": n " << n << (t.modulate ? ", modulate" : ", decal")
                          << (t.stepping == TextureStepping::affine ? ", affine" : ", hyperbolic") << ", texture "
                          << t.texture->columns << " x " << t.texture->rows << ": pixels "
                          << (a.pixels == b.pixels ? "equal" : "differ");
    }
    EXPECT_EQ(differing, 0) << "of " << taken << " spans";
}

// The notes' wrap (an index past the array) and corrected stepping are left to the
// one-pixel loop: the kernel declines, touching nothing.
TEST(SpanKernel, TexturedDeclinesWhatItDoesNotDo) {
    Texture texture;
    texture.columns = texture.rows = 2;
    texture.texels.assign(4, glm::u8vec3(9));
    TexturedSpan t;
    t.texture = &texture;
    SpanInput in;
    std::uint32_t depth[8] = {7, 7, 7, 7, 7, 7, 7, 7};
    std::uint8_t pixels[24] = {};
    t.wrap = TextureWrap::notes;
    EXPECT_FALSE(texturedEightAtATime(t, in, 8, depth, pixels, 0));
    t.wrap = TextureWrap::repeat;
    t.stepping = TextureStepping::corrected;
    EXPECT_FALSE(texturedEightAtATime(t, in, 8, depth, pixels, 0));
    for (std::uint32_t d : depth) EXPECT_EQ(d, 7u);
    for (std::uint8_t p : pixels) EXPECT_EQ(p, 0);
}

// A depth from a plane (the light pass) is not the kernel's: it declines, doing nothing.
TEST(SpanKernel, PlaneDepthIsLeftToTheChunkLoops) {
    SpanInput in;
    in.plane = true;
    std::uint32_t depth[8] = {7, 7, 7, 7, 7, 7, 7, 7};
    EXPECT_FALSE(spanEightAtATime(SpanFill::depthOnly, in, 8, depth, nullptr, nullptr, 0));
    for (std::uint32_t d : depth) EXPECT_EQ(d, 7u);
}

}  // namespace
}  // namespace rs
