// core/trace/fill_counts.cpp: a count of writes per pixel.
#include "core/trace/fill_counts.h"

#include <algorithm>

namespace rs {

std::vector<std::uint8_t> writesPerPixel(const Timeline& timeline, int width, int height, std::int64_t records) {
    std::vector<std::uint8_t> writes(std::size_t(width) * height, 0);
    auto pixels = timeline.pixels();
    records = std::clamp<std::int64_t>(records, 0, std::int64_t(pixels.size()));
    for (std::int64_t i = 0; i < records; ++i) {
        const PixelRecord& p = pixels[i];
        if (!(p.flags & kPixelWritten)) continue;  // the depth test failed: nothing written
        countWrite(writes[std::size_t(p.y) * width + p.x]);
    }
    return writes;
}

FillCounts fillCounts(const Timeline& timeline, int width, int height) {
    FillCounts c;
    c.pixelRecords = std::int64_t(timeline.pixels().size());
    for (const PixelRecord& p : timeline.pixels())
        if (!(p.flags & kPixelWritten)) ++c.depthFailures;
    addPixelsWritten(writesPerPixel(timeline, width, height, c.pixelRecords), c);
    return c;
}

void addPixelsWritten(const std::vector<std::uint8_t>& writesPerPixel, FillCounts& c) {
    for (std::uint8_t w : writesPerPixel) {
        c.pixelsWritten += w >= 1;
        c.pixelsWrittenTwiceOrMore += w == 2;
    }
}

}  // namespace rs
