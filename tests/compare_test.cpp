// Image comparison: differences counted by hand on tiny images.
#include <gtest/gtest.h>

#include "core/image/compare.h"

namespace rs {
namespace {

TEST(Compare, CountsDifferingPixelsAndTheirLargestChannel) {
    Image a(2, 2), b(2, 2);
    b.at(1, 0)[1] = 10;  // one pixel off by 10 in green
    b.at(0, 1)[0] = 3;   // another off by 3 in red and 7 in blue: its difference is 7
    b.at(0, 1)[2] = 7;
    Comparison c = compare(a, b);
    EXPECT_EQ(c.pixels, 4);
    EXPECT_EQ(c.differing, 2);
    EXPECT_EQ(c.max, 10);
    EXPECT_DOUBLE_EQ(c.mean, (10 + 7) / 4.0);
}

TEST(Compare, IdenticalImagesHaveNoDifference) {
    Image a(3, 1);
    a.at(2, 0)[0] = 200;
    Comparison c = compare(a, a);
    EXPECT_EQ(c.differing, 0);
    EXPECT_EQ(c.max, 0);
}

TEST(Compare, HeatMapMarksOnlyDifferingPixelsRed) {
    Image a(2, 1), b(2, 1);
    b.at(1, 0)[0] = 1;
    Image heat = heatMap(a, b);
    EXPECT_EQ(heat.at(0, 0)[0], 0);    // equal: dim gray of black
    EXPECT_EQ(heat.at(1, 0)[0], 128);  // a difference of 1: red 124 + 4
    EXPECT_EQ(heat.at(1, 0)[2], 0);
}

TEST(Compare, ToByteRoundsToNearest) {
    EXPECT_EQ(toByte(0.0f), 0);
    EXPECT_EQ(toByte(1.0f), 255);
    EXPECT_EQ(toByte(0.5f), 128);        // 127.5 rounds up
    EXPECT_EQ(toByte(0.498f), 127);      // 126.99
    EXPECT_EQ(toByte(2.0f), 255);        // clamped
    EXPECT_EQ(toByte(-1.0f), 0);
}

}  // namespace
}  // namespace rs
