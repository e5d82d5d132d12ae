// core/trace/timeline.h: a recorded run of the pipeline, steppable forward and backward.
//
// A Timeline is the steppable state of DESIGN.md: every record the pipeline reported, in
// order, each one a step. Steps are numbered 0, 1, 2, ...; a viewer moves by one step
// (a pixel), or to the next or previous scan line, polygon or stage begin.
// frameAt(step) rebuilds the framebuffer as it was just after that step: each pixel
// record keeps what it overwrote, so a step back is an undo; checkpoints (a copy of the
// framebuffer every so many pixel records) make a long jump quick.
//
// Storage: pixel records (28 bytes each) sit in one array; every other record is an
// Event carrying its own step number and the index of the first pixel after it, so a
// pixel's step needs no extra storage.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/raster/framebuffer.h"
#include "core/trace/records.h"
#include "core/trace/sink.h"

namespace rs {

enum class StepKind : std::uint8_t { stage, vertex, polygon, scanline, pixel };

// A step and the records it belongs to (-1 where there is none yet).
struct StepInfo {
    StepKind kind = StepKind::stage;
    std::int64_t step = 0;
    Stage stage = Stage::vertex;  // the stage this step is in
    int vertex = -1;              // index into vertices() (vertex steps)
    int polygon = -1;             // the polygon being filled (raster steps)
    int scanline = -1;            // the scan line being filled
    int pixel = -1;               // index into pixels() (pixel steps)
};

class Timeline {
public:
    Timeline() = default;
    explicit Timeline(const Framebuffer& cleared) { reset(cleared); }

    // Starts over from the cleared frame, keeping the memory already taken (a viewer
    // re-recording after every change, or a benchmark, then writes no new pages).
    void reset(const Framebuffer& cleared);

    // Appending, in the pipeline's order (the Recorder does this).
    void beginStage(Stage stage);
    void addVertex(const VertexRecord& r);
    void addPolygon(const PolygonRecord& r);
    void addScanline(const ScanlineRecord& r);
    // A pixel, written in place: the slot for its record, then the commit. now is the
    // framebuffer just after this pixel (the tiler's own), for checkpoints.
    PixelRecord& nextPixel() {
        if (pixelCount_ == pixels_.size()) pixels_.resize(pixels_.size() * 2 + 4096);
        return pixels_[pixelCount_];
    }
    void commitPixel(const Framebuffer& now);

    std::int64_t stepCount() const { return stepCount_; }
    StepInfo at(std::int64_t step) const;

    // The next (or previous) step of that kind after (before) `step`; a pixel step is
    // simply the next step. Returns stepCount() - 1 (or 0) when there is none.
    std::int64_t next(std::int64_t step, StepKind kind) const;
    std::int64_t previous(std::int64_t step, StepKind kind) const;

    // The framebuffer just after `step` (-1: before the first step, the cleared image).
    Framebuffer frameAt(std::int64_t step) const;
    // The same, moved from `fb` (which shows the frame after `from`) by undo or redo.
    void moveFrame(Framebuffer& fb, std::int64_t from, std::int64_t to) const;

    const std::vector<VertexRecord>& vertices() const { return vertices_; }
    const std::vector<PolygonRecord>& polygons() const { return polygons_; }
    const std::vector<ScanlineRecord>& scanlines() const { return scanlines_; }
    std::span<const PixelRecord> pixels() const { return {pixels_.data(), pixelCount_}; }

    // How many pixel records have a step <= step.
    std::int64_t pixelsThrough(std::int64_t step) const;
    std::size_t checkpointCount() const { return checkpointCount_; }

private:
    struct Event {
        StepKind kind;
        Stage stage;
        int index;                // into the vector of its kind
        int polygon, scanline;    // the polygon and scan line current at this event
        std::int64_t step;        // its step number
        std::int64_t firstPixel;  // pixels_.size() when it was added
    };
    std::int64_t pushEvent(StepKind kind, int index);
    void takeCheckpoint(const Framebuffer& now);
    int eventAtOrBefore(std::int64_t step) const;  // -1 if none
    void apply(Framebuffer& fb, std::int64_t from, std::int64_t to) const;  // redo pixels [from, to)
    void undo(Framebuffer& fb, std::int64_t from, std::int64_t to) const;   // undo pixels [to, from)

    std::vector<Event> events_;
    std::vector<VertexRecord> vertices_;
    std::vector<PolygonRecord> polygons_;
    std::vector<ScanlineRecord> scanlines_;
    std::vector<PixelRecord> pixels_;  // the first pixelCount_ are this recording's
    std::size_t pixelCount_ = 0;       // (written by index: much faster than push_back here)
    std::vector<Framebuffer> checkpoints_;  // [k - 1]: the frame after k * interval_ pixels
    int clearedWidth_ = 0, clearedHeight_ = 0;     // checkpoint 0, the cleared frame
    std::array<std::uint8_t, 3> clearColor_{};
    std::size_t checkpointCount_ = 0;       // how many of checkpoints_ are this recording's
    std::size_t nextCheckpoint_ = 0;        // pixels_.size() at which to take the next one
    std::size_t interval_ = 1 << 16;
    std::int64_t stepCount_ = 0;
    Stage stage_ = Stage::vertex;
};

// The sink that fills a Timeline; `live` is the framebuffer the pipeline draws into.
struct Recorder {
    static constexpr bool records = true;
    Timeline& timeline;
    const Framebuffer& live;
    void stage(Stage s) { timeline.beginStage(s); }
    void vertex(const VertexRecord& r) { timeline.addVertex(r); }
    void polygon(const PolygonRecord& r) { timeline.addPolygon(r); }
    void scanline(const ScanlineRecord& r) { timeline.addScanline(r); }
    PixelRecord& pixelSlot() { return timeline.nextPixel(); }
    void pixel(const PixelRecord&, const PixelDetail&) { timeline.commitPixel(live); }
};

}  // namespace rs
