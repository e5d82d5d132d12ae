// Topic 3's texture(s, t), worked by hand: the notes' example texel, repeating by the
// fractional part, where the formula as printed fails (s = 1, large s), nearest and
// bilinear reading, and the procedural textures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/image/image.h"
#include "core/texture/procedural.h"
#include "core/texture/texture.h"

namespace rs {
namespace {

// A C x R bitmap whose texel (c, r) holds (c, r, 0), so a read says which texel it was.
Texture numbered(int columns, int rows) {
    Texture t;
    t.columns = columns;
    t.rows = rows;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c) t.texels.push_back(glm::u8vec3(c % 256, r % 256, 0));
    return t;
}

// The notes: "If R = 400 and C = 600, then the texture (0.261, 0.783) evaluates to
// txtr[156][313]": 0.261 * 600 = 156.6 and 0.783 * 400 = 313.2, truncated.
TEST(Texture, TheNotesExampleReadsTexel156And313) {
    EXPECT_EQ(notesTexel(0.261f, 0.783f, 600, 400), glm::ivec2(156, 313));
    Texture t = numbered(600, 400);
    EXPECT_EQ(nearestTexel(t, {0.261f, 0.783f}, TextureWrap::repeat), glm::ivec2(156, 313));
    EXPECT_EQ(nearestTexel(t, {0.261f, 0.783f}, TextureWrap::clamp), glm::ivec2(156, 313));
}

// "s = 2.67 ... uses only the fractional part 0.67"; (2.6, 3.77) is textured with
// texture(0.6, 0.77); and so -0.25 reads 0.75.
TEST(Texture, RepeatingUsesOnlyTheFractionalPart) {
    EXPECT_NEAR(repeatFraction(2.67f), 0.67f, 1e-6f);
    EXPECT_EQ(repeatFraction(-0.25f), 0.75f);
    EXPECT_EQ(repeatFraction(3.0f), 0.0f);
    // 256 texels a side, so that none of these points lies on a texel's edge (at 100, 2.6
    // and 0.6 both fall on column 60's edge, and the floats 2.5999999 and 0.60000002 fall
    // on either side of it).
    Texture t = numbered(256, 256);
    auto at = [&](float s, float u) { return nearestTexel(t, {s, u}, TextureWrap::repeat); };
    EXPECT_EQ(at(2.67f, 0), at(0.67f, 0));
    EXPECT_EQ(at(2.67f, 0), glm::ivec2(171, 0));     // 0.67 * 256 = 171.52
    EXPECT_EQ(at(2.6f, 3.77f), at(0.6f, 0.77f));
    EXPECT_EQ(at(2.6f, 3.77f), glm::ivec2(153, 197));  // 153.6, 197.12
    EXPECT_EQ(at(-0.25f, -1.25f), glm::ivec2(192, 192));
}

// The formula as printed reads one past the last column at s = 1 exactly, and a
// negative index below 0; the wraps keep every read inside the bitmap.
TEST(Texture, TheFormulaAsPrintedFailsAtOneAndWrapsDoNot) {
    EXPECT_EQ(notesTexel(1.0f, 1.0f, 600, 400), glm::ivec2(600, 400)) << "txtr[C][R]: outside the array";
    EXPECT_EQ(notesTexel(-0.25f, 0, 600, 400).x, -150);
    Texture t = numbered(600, 400);
    EXPECT_EQ(nearestTexel(t, {1.0f, 1.0f}, TextureWrap::repeat), glm::ivec2(0, 0)) << "1.0 repeats as 0.0";
    EXPECT_EQ(nearestTexel(t, {1.0f, 1.0f}, TextureWrap::clamp), glm::ivec2(599, 399));
    EXPECT_EQ(nearestTexel(t, {-7.0f, 12.5f}, TextureWrap::clamp), glm::ivec2(0, 399));
    // The largest float below 1 reads the last texel, never C, even at 4096 texels.
    Texture big = numbered(4096, 1);
    EXPECT_EQ(nearestTexel(big, {0.99999994f, 0}, TextureWrap::repeat).x, 4095);
    EXPECT_EQ(nearestTexel(big, {0.99999994f, 0}, TextureWrap::clamp).x, 4095);
}

// The "break it" switch notes-index: the formula as printed, read from the notes' array
// txtr[C][R] as C lays it out (element c R + r). Worked by hand on C = 4, R = 2.
TEST(Texture, TheNotesIndexReadsTheNextColumnOrPastTheArray) {
    Texture t = numbered(4, 2);
    auto at = [&](float s, float u) { return nearestTexel(t, {s, u}, TextureWrap::notes); };
    EXPECT_EQ(at(0.3f, 0.2f), glm::ivec2(1, 0));    // (int)1.2, (int)0.4: in range, itself
    EXPECT_EQ(at(0.5f, 1.0f), glm::ivec2(3, 0));    // [2][2] is element 2*2 + 2 = 6: column 3's bottom texel
    EXPECT_EQ(at(1.0f, 0.5f), glm::ivec2(-1, -1));  // [4][1] is element 9 of 8: past the end
    EXPECT_EQ(at(1.5f, 0.0f), glm::ivec2(-1, -1));  // a repeated face's s = 1.5: past the end, no fraction taken
    EXPECT_EQ(at(-0.1f, 0.5f), glm::ivec2(0, 1));   // (int) truncates toward 0: -0.4 reads column 0
    EXPECT_EQ(at(-0.3f, 0.0f), glm::ivec2(-1, -1)); // [-1][0]: before the array
    EXPECT_EQ(texelColor(t, at(1.0f, 0.5f)), kPastTheArray);
    EXPECT_EQ(sampleTexture(t, {1.0f, 0.5f}, TextureFilter::linear, TextureWrap::notes), kPastTheArray);
    EXPECT_EQ(nearestTexel(t, {1e30f, 0}, TextureWrap::notes), glm::ivec2(-1, -1));  // no int overflow
}

// A float keeps 24 bits: at s near 1e6 the fraction moves in steps of 1/16, and from
// 2^23 on it is 0 (every such s reads column 0).
TEST(Texture, LargeCoordinatesKeepFewBitsOfTheirFraction) {
    float s = 1e6f + 0.3f;  // stored as 1000000.3125
    EXPECT_EQ(repeatFraction(s), 0.3125f);
    EXPECT_EQ(repeatFraction(-1e6f - 0.3f), 1.0f - 0.3125f);
    EXPECT_EQ(repeatFraction(8388608.0f + 0.5f), 0.0f);
    EXPECT_EQ(repeatFraction(3e9f), 0.0f);
    Texture t = numbered(16, 1);
    EXPECT_EQ(nearestTexel(t, {s, 0}, TextureWrap::repeat).x, 5);  // 0.3125 * 16
    EXPECT_EQ(nearestTexel(t, {3e9f, 0}, TextureWrap::repeat).x, 0);
    EXPECT_EQ(repeatFraction(std::numeric_limits<float>::infinity()), 0.0f);
    EXPECT_EQ(repeatFraction(std::nanf("")), 0.0f);
}

// Bilinear: a black and a white texel; at the first's center black, half way white and
// black in equal parts; at s = 0 repeat mixes in the last texel, clamp does not.
// Nearest filtering's index in integers (a mask for a power-of-two side) against its
// definition, floor(s n) mod n (repeat) or min(floor(s n), n - 1) on s clamped (clamp),
// worked in double with std::floor and std::fmod: the same texel across s from -40 to 40
// (texel edges, negatives, both kinds of side) and at the edges of the integer route.
TEST(Texture, NearestIndexInIntegersIsTheFloorAndWrap) {
    auto reference = [](float s, int n, TextureWrap wrap) {
        if (wrap == TextureWrap::clamp) return int(std::min(std::floor(std::clamp(double(s), 0.0, 1.0) * n), double(n - 1)));
        double m = std::fmod(std::floor(double(s) * n), double(n));
        return int(m < 0 ? m + n : m);
    };
    for (int n : {1, 3, 64, 256, 600})
        for (TextureWrap wrap : {TextureWrap::repeat, TextureWrap::clamp}) {
            Texture t = numbered(n, 5);
            for (int i = -40 * 1024; i <= 40 * 1024; ++i) {
                float s = float(i) / 1024.0f;
                for (float v : {s, std::nextafter(s, -100.0f), std::nextafter(s, 100.0f)})
                    ASSERT_EQ(nearestTexel(t, {v, 0.5f}, wrap).x, reference(v, n, wrap)) << "s = " << v << ", n = " << n;
            }
            for (float big : {1e13f, -1e13f, 3e15f, -3e15f, 1e30f, -1e30f})
                EXPECT_EQ(nearestTexel(t, {big, 0.5f}, wrap).x, reference(big, n, wrap)) << "s = " << big << ", n = " << n;
        }
}

// The decal fast path copies a texel's bytes: the bytes toByte makes of texelColor, for
// every byte, and past the notes' array.
TEST(Texture, TexelBytesAreTheRoundedTexelColor) {
    Texture t = numbered(256, 256);
    for (int c = 0; c < 256; ++c) {
        glm::vec3 color = texelColor(t, {c, 255 - c});
        EXPECT_EQ(texelBytes(t, {c, 255 - c}), glm::u8vec3(toByte(color.r), toByte(color.g), toByte(color.b)));
    }
    EXPECT_EQ(texelBytes(t, {-1, -1}), glm::u8vec3(toByte(kPastTheArray.r), toByte(kPastTheArray.g), toByte(kPastTheArray.b)));
}

TEST(Texture, BilinearWeighsTheFourNearestTexels) {
    Texture t;
    t.columns = 2;
    t.rows = 1;
    t.texels = {glm::u8vec3(0), glm::u8vec3(255)};
    auto linear = [&](float s, TextureWrap w) { return sampleTexture(t, {s, 0.5f}, TextureFilter::linear, w).r; };
    EXPECT_FLOAT_EQ(linear(0.25f, TextureWrap::repeat), 0.0f);
    EXPECT_FLOAT_EQ(linear(0.5f, TextureWrap::repeat), 0.5f);
    EXPECT_FLOAT_EQ(linear(0.75f, TextureWrap::repeat), 1.0f);
    EXPECT_FLOAT_EQ(linear(0.0f, TextureWrap::repeat), 0.5f);
    EXPECT_FLOAT_EQ(linear(0.0f, TextureWrap::clamp), 0.0f);
    EXPECT_FLOAT_EQ(linear(1.0f, TextureWrap::clamp), 1.0f);
    EXPECT_FLOAT_EQ(sampleTexture(t, {0.6f, 0.5f}, TextureFilter::nearest, TextureWrap::repeat).r, 1.0f);
    // A 1 x 1 texture reads its one texel everywhere, either way.
    Texture one;
    one.columns = one.rows = 1;
    one.texels = {glm::u8vec3(51, 102, 204)};
    for (float s : {-3.7f, 0.0f, 0.5f, 1.0f, 1e6f})
        for (TextureFilter f : {TextureFilter::nearest, TextureFilter::linear}) {
            glm::vec3 c = sampleTexture(one, {s, s}, f, TextureWrap::repeat);
            EXPECT_NEAR(c.r, 0.2f, 1e-6f);
            EXPECT_NEAR(c.b, 0.8f, 1e-6f);
        }
}

// fakesphere as printed: 1 at the center, 1 - 0.15 / 0.3 = 0.5 half way out, 0.2
// outside the circle of radius 0.3.
TEST(Texture, FakesphereAsPrinted) {
    EXPECT_FLOAT_EQ(fakesphere(0.5f, 0.5f), 1.0f);
    EXPECT_NEAR(fakesphere(0.5f, 0.65f), 0.5f, 1e-6f);
    EXPECT_NEAR(fakesphere(0.65f, 0.5f), 0.5f, 1e-6f);
    EXPECT_FLOAT_EQ(fakesphere(0.0f, 0.0f), 0.2f);
    EXPECT_FLOAT_EQ(fakesphere(0.5f, 0.81f), 0.2f);
    Texture baked = bakeFakesphere(64, 64);
    EXPECT_EQ(baked.texel(0, 0), glm::u8vec3(51));                       // 0.2 * 255
    EXPECT_GT(baked.texel(32, 32).r, 240);                               // next to the center
    EXPECT_EQ(baked.texel(31, 31), baked.texel(32, 32));                 // symmetric about it
}

TEST(Texture, CheckerboardAlternatesByCheck) {
    Texture t = makeCheckerboard(64, 8, glm::vec3(1, 0, 0), glm::vec3(0, 0, 1));
    EXPECT_EQ(t.columns, 64);
    EXPECT_EQ(t.texel(0, 0), glm::u8vec3(255, 0, 0));
    EXPECT_EQ(t.texel(7, 7), glm::u8vec3(255, 0, 0));
    EXPECT_EQ(t.texel(8, 0), glm::u8vec3(0, 0, 255));
    EXPECT_EQ(t.texel(0, 8), glm::u8vec3(0, 0, 255));
    EXPECT_EQ(t.texel(8, 8), glm::u8vec3(255, 0, 0));
    EXPECT_EQ(t.texel(63, 63), glm::u8vec3(255, 0, 0));
}

TEST(Texture, HalvedAveragesEachTwoByTwo) {
    // 2 x 2 texels (0, 0, 0), (255, 0, 0), (0, 255, 0), (1, 1, 3) -> one texel, their mean
    // rounded (sum + 2) / 4: red (256 + 2) / 4 = 64, green the same, blue (3 + 2) / 4 = 1.
    Texture t;
    t.columns = t.rows = 2;
    t.texels = {{0, 0, 0}, {255, 0, 0}, {0, 255, 0}, {1, 1, 3}};
    Texture h = halved(t);
    ASSERT_EQ(h.columns, 1);
    ASSERT_EQ(h.rows, 1);
    EXPECT_EQ(h.texel(0, 0), glm::u8vec3(64, 64, 1));
    // A 4 x 1 strip halves along its length only.
    t.columns = 4, t.rows = 1;
    t.texels = {{10, 0, 0}, {20, 0, 0}, {30, 0, 0}, {41, 0, 0}};
    h = halved(t);
    ASSERT_EQ(h.columns, 2);
    ASSERT_EQ(h.rows, 1);
    EXPECT_EQ(h.texel(0, 0).r, 15);
    EXPECT_EQ(h.texel(1, 0).r, 36);  // (30 + 41 + 1) / 2 = 36
}

}  // namespace
}  // namespace rs
