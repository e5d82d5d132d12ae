// core/trace/stream.h: a run of the pipeline seen one step at a time, keeping nothing.
//
// A Timeline keeps every record, so that a viewer can step back; a scene of a thousand
// full-screen quads makes billions of them. `trace --from K --count N` needs only N, and
// `trace --summary` only counts. Two sinks serve them:
//   - StreamSink hands each step to a function as it happens, numbered exactly as a
//     Timeline numbers its steps, with the polygon and scan line it belongs to; the
//     function says when it has seen enough, and the run stops there. Memory: one
//     polygon record and one scan line record, whatever the scene.
//   - counting (countRun): the numbers of each kind of record and the fill counts, with
//     one byte per image pixel.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/trace/fill_counts.h"
#include "core/record/records.h"
#include "core/record/sink.h"
#include "core/trace/timeline.h"

namespace rs {

// One step as it happens. Pointers are valid during the call only; those that do not
// apply to the step's kind are null.
struct StreamStep {
    StepKind kind = StepKind::stage;
    std::int64_t step = 0;               // its number in the whole run (as Timeline::at)
    const StageRecord* stage = nullptr;  // the stage it is in
    int polygon = -1, scanline = -1;     // the indices a Timeline would give its records
    const VertexRecord* vertex = nullptr;
    const ProjectionRecord* projection = nullptr;
    const PolygonRecord* polygonRecord = nullptr;    // the current polygon (polygon, scan line, pixel steps)
    const ScanlineRecord* scanlineRecord = nullptr;  // the current scan line (scan line, pixel steps)
    const PixelRecord* pixel = nullptr;
    const FragmentRecord* side = nullptr;     // a pixel's side data, where its stage keeps it
};

// Thrown by StreamSink to end the run early (caught by stream()).
struct StreamEnd {};

struct StreamSink {
    static constexpr bool records = true;
    static constexpr bool wantsDetail = false;
    std::function<bool(const StreamStep&)> see;  // false: enough, stop the run

    void stage(const StageRecord& s) {
        stageNow = s;
        polygonIndex = scanlineIndex = -1;
        emit(StepKind::stage);
    }
    void vertex(const VertexRecord& r) {
        StreamStep s = step(StepKind::vertex);
        s.vertex = &r;
        send(s);
    }
    void projection(const ProjectionRecord& r) {
        StreamStep s = step(StepKind::projection);
        s.projection = &r;
        send(s);
    }
    void polygon(const PolygonRecord& r) {
        polygonNow = r;
        ++polygons;
        polygonIndex = int(polygons - 1);
        scanlineIndex = -1;
        emit(StepKind::polygon);
    }
    ScanlineRecord& scanlineSlot() { return scanlineNow; }
    void scanline(const ScanlineRecord& r) {
        if (&r != &scanlineNow) scanlineNow = r;
        ++scanlines;
        scanlineIndex = int(scanlines - 1);
        emit(StepKind::scanline);
    }
    PixelRecord& pixelSlot() { return slot; }
    std::byte* sideSlot() { return sideBytes.data(); }
    void pixel(const PixelRecord& r, const PixelDetail&) {
        StreamStep s = step(StepKind::pixel);
        s.pixel = &r;
        if (stageNow.pixelSides) {
            side = unpackFragment(sideBytes.data(), stageNow.pixelSides, stageNow.layout);
            s.side = &side;
        }
        send(s);
    }

    std::int64_t steps = 0, polygons = 0, scanlines = 0;
    int polygonIndex = -1, scanlineIndex = -1;
    StageRecord stageNow;
    PolygonRecord polygonNow;
    ScanlineRecord scanlineNow;
    PixelRecord slot;
    std::array<std::byte, kMaxFragmentBytes> sideBytes;
    FragmentRecord side;

private:
    StreamStep step(StepKind kind) {
        StreamStep s;
        s.kind = kind;
        s.step = steps++;
        s.stage = &stageNow;
        s.polygon = kind == StepKind::stage || kind == StepKind::vertex || kind == StepKind::projection ? -1 : polygonIndex;
        s.scanline = kind == StepKind::scanline || kind == StepKind::pixel ? scanlineIndex : -1;
        if (s.polygon >= 0) s.polygonRecord = &polygonNow;
        if (s.scanline >= 0) s.scanlineRecord = &scanlineNow;
        return s;
    }
    void emit(StepKind kind) { send(step(kind)); }
    void send(const StreamStep& s) {
        if (!see(s)) throw StreamEnd{};
    }
};

// What a whole run would record, counted and not kept.
struct RunCounts {
    std::int64_t steps = 0, vertices = 0, projections = 0, polygons = 0, scanlines = 0, sideBytes = 0;  // (sideBytes: the packed fragment records)
    std::int64_t scanlineNumberBytes = 0;  // the scan line records' value sets, packed (records.h)
    FillCounts fills;  // of the image (target 0)
    // The memory a Timeline of this run takes, in bytes, as timelineBytes() counts it.
    std::int64_t bytes = 0;
};

}  // namespace rs

namespace rs {

// The sink that counts: every record, and the writes to each pixel of the image (one byte
// a pixel, counting no further than 2).
struct CountSink {
    static constexpr bool records = true;
    static constexpr bool wantsDetail = false;
    RunCounts counts;
    int width = 0;
    std::vector<std::uint8_t> writes;  // window order, width * height
    int targetNow = 0;
    std::int64_t sidesNow = 0;  // the bytes of side data the current stage keeps a pixel

    void stage(const StageRecord& s) {
        ++counts.steps;
        targetNow = s.target;
        sidesNow = std::int64_t(fragmentBytes(s.pixelSides, s.layout));
    }
    void vertex(const VertexRecord&) { ++counts.steps, ++counts.vertices; }
    void projection(const ProjectionRecord&) { ++counts.steps, ++counts.projections; }
    void polygon(const PolygonRecord&) { ++counts.steps, ++counts.polygons; }
    ScanlineRecord& scanlineSlot() { return line; }
    void scanline(const ScanlineRecord& r) {
        ++counts.steps, ++counts.scanlines;
        counts.scanlineNumberBytes += std::int64_t(scanlineNumberBytes(r.layout));
    }
    PixelRecord& pixelSlot() { return slot; }
    std::byte* sideSlot() { return sideBytes.data(); }
    void pixel(const PixelRecord& r, const PixelDetail&) {
        ++counts.steps;
        ++counts.fills.pixelRecords;
        counts.sideBytes += sidesNow;
        if (targetNow != 0) return;
        if (!(r.flags & kPixelWritten)) { ++counts.fills.depthFailures; return; }
        countWrite(writes[std::size_t(r.y) * width + r.x]);
    }
    PixelRecord slot;
    ScanlineRecord line;
    std::array<std::byte, kMaxFragmentBytes> sideBytes;
};

}  // namespace rs
