// core/record/sink.h: where the pipeline's steps go (docs/architecture.md, "The stepping model").
//
// Each algorithm is written once, as a function template over a Sink. The pipeline
// calls the sink at each step: a stage begins, a vertex is done, a polygon begins, a scan
// line begins, a pixel is decided. What the sink does with them is its own business:
//   - NullSink does nothing. Its `records` is false, and the pipeline builds a record only
//     `if constexpr (Sink::records)`, so with a NullSink that code is not even compiled:
//     the fast path, for final images and speed.
//   - Recorder (trace/timeline.h) appends every record to a Timeline.
//   - PixelProbe (pipeline/explain.h) keeps only what happens at one pixel.
//   - StreamSink (trace/stream.h) hands each step to a function and keeps nothing;
//     CountSink (the same file) counts the records and the writes to each pixel.
// A scan line's record is written straight into the slot scanlineSlot() gives, then
// handed over by scanline(). A pixel record is written straight into the slot pixelSlot()
// gives (the recorder's next place in its timeline), and, in a stage that keeps fragment
// records, the record packed into the place sideSlot() gives (records.h,
// kMaxFragmentBytes at most); then pixel() hands both over, with a PixelDetail (the same
// values at full precision, for `explain`).
//
// A sink may keep scan line records packed (the Recorder: `packsScanlines` true): then
// scanlineSlot(numberBytes) gives a place for the record's head and one for its value set,
// packed to the layout's numbers (records.h, scanlineNumberBytes), and scanline() hands
// them over.
//
// A sink may take a scan line's pixels a run at a time (the Recorder: `runs` true): then
// the tiler asks how many pixels may come before its next checkpoint
// (pixelsBeforeCheckpoint), takes the places for up to that many records at once
// (pixelSlots(n), and sideSlots(n) in a stage that keeps fragment records), writes them
// (raster/span_recorded.h) and hands them over together (pixels(n)). The places are one
// after the other, and the fragment records' have kRunSlack bytes of room after the last:
// the tiler writes a fragment record with wide stores that may run that far past its end.
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

#include "core/record/records.h"

namespace rs {

// The bytes after a run's last fragment record that the tiler may write over (and the next
// record then writes again).
inline constexpr std::size_t kRunSlack = 32;

// The unrounded values behind a PixelRecord (for `explain`; not kept in timelines).
struct PixelDetail {
    double g = 0;          // the fraction across the span, (x + 0.5 - xl) / (xr - xl)
    glm::vec3 value{0};    // the interpolated color, or the interpolated normal (Phong)
    glm::vec3 color{0};    // the pixel's color before rounding
    glm::vec3 eye{0};      // the interpolated eye-space position (Phong)
    double depth = 0;      // window depth 0..1
};

// Where a packed scan line record goes: its head, and its value set's numbers.
struct PackedScanline {
    ScanlineHead* head;
    std::byte* numbers;
};

struct NullSink {
    static constexpr bool records = false;
    static constexpr bool wantsDetail = false;  // PixelDetail is worked out only for sinks that keep it
    void stage(const StageRecord&) {}
    void vertex(const VertexRecord&) {}
    void projection(const ProjectionRecord&) {}
    void polygon(const PolygonRecord&) {}
    ScanlineRecord& scanlineSlot() { return line; }
    void scanline(const ScanlineRecord&) {}
    PixelRecord& pixelSlot() { return slot; }
    void pixel(const PixelRecord&, const PixelDetail&) {}
    PixelRecord slot;
    ScanlineRecord line;
};

}  // namespace rs
