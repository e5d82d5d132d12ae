// core/trace/fill_counts.h: how often each pixel was filled, from a recording.
//
// The notes' <= loops fill a pixel whose center lies on an edge shared by two polygons
// twice (a double fill); OpenGL's rule fills it once. In a scene whose polygons only
// meet at edges (no overlap, no depth), a pixel written more than once is exactly such
// a double fill, so these counts show the difference between the conventions.
#pragma once

#include <cstdint>
#include <vector>

#include "core/trace/timeline.h"

namespace rs {

struct FillCounts {
    std::int64_t pixelRecords = 0;   // every pixel decided
    std::int64_t depthFailures = 0;  // decided but not written: the depth test failed
    std::int64_t pixelsWritten = 0;  // distinct pixels written at least once
    std::int64_t pixelsWrittenTwiceOrMore = 0;  // distinct pixels written by two or more records
};

FillCounts fillCounts(const Timeline& timeline, int width, int height);

// One more write to a pixel's count (counting no further than 2, "twice or more"), and
// the distinct pixels written once and twice or more, added to c.
inline void countWrite(std::uint8_t& writes) { writes = writes < 2 ? std::uint8_t(writes + 1) : writes; }
void addPixelsWritten(const std::vector<std::uint8_t>& writesPerPixel, FillCounts& c);

// How many times each pixel was written by the first `records` pixel records, counting
// no further than 2 ("twice or more"); indexed y * width + x, window order (row 0 at the
// bottom). The app marks the 2s as the timeline plays.
std::vector<std::uint8_t> writesPerPixel(const Timeline& timeline, int width, int height, std::int64_t records);

}  // namespace rs
