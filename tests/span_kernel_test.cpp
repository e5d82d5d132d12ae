// The fast path's span kernel, eight pixels at a time (AVX2), against the per-pixel
// arithmetic it must equal, bit for bit: depthAt, the GL_LESS test, wAt, colorAt and
// byteValue (span_kernel.h, image.h), one pixel at a time. Random spans, with the edges
// where the two could part: spans of every length around a multiple of eight, tails at
// the row's end, colors far outside 0..1, NaN and infinite w, depths beyond the 24-bit range.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/raster/span_kernel.h"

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
        if (trial % 89 == 0) in.q = 0, in.qInc = 0;          // w = 1/0 = inf for every pixel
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
