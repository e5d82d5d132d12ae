// core/trace/fill_counts.cpp: a count of writes per pixel.
#include "core/trace/fill_counts.h"

#include <vector>

namespace rs {

FillCounts fillCounts(const Timeline& timeline, int width, int height) {
    FillCounts c;
    std::vector<std::uint8_t> writes(std::size_t(width) * height, 0);
    for (const PixelRecord& p : timeline.pixels()) {
        ++c.pixelRecords;
        if (!(p.flags & kPixelWritten)) {
            ++c.depthFailures;
            continue;
        }
        std::uint8_t& w = writes[std::size_t(p.y) * width + p.x];
        if (w == 0) ++c.pixelsWritten;
        if (w == 1) ++c.pixelsWrittenTwiceOrMore;
        if (w < 2) ++w;
    }
    return c;
}

}  // namespace rs
