// core/trace/timeline.h: a recorded run of the pipeline, steppable forward and backward.
//
// A Timeline is the steppable state (docs/architecture.md): every record the pipeline reported, in
// order, each one a step. Steps are numbered 0, 1, 2, ...; a viewer moves by one step
// (a pixel), or to the next or previous scan line, polygon or stage begin.
// frameAt(step) rebuilds the framebuffer as it was just after that step: each pixel
// record keeps what it overwrote, so a step back is an undo; checkpoints (a copy of the
// framebuffer every so many pixel records) make a long jump quick.
//
// Stages are data: each begins with a StageRecord naming its kind, its pass and the
// target its pixels go into (the image, or a depth-only buffer of another pass), so a
// timeline can step through a pass into a second target and back; frameAt gives the
// frame of any target at any step, each target with checkpoints of its own.
//
// Storage: pixel records (16 bytes each) sit in one array; every other record is an
// Event carrying its own step number and the index of the first pixel after it, so a
// pixel's step needs no extra storage. A scan line's record is kept as its head and its
// value set packed to the layout's numbers (records.h: 260 bytes a Gouraud line, where
// the whole record takes 760), and unpacked as it is read (scanlines(),
// scanline_records.h). Stages whose StageRecord says pixelSides keep one FragmentRecord
// per pixel record beside it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include "core/image/framebuffer.h"
#include "core/record/records.h"
#include "core/record/sink.h"
#include "core/trace/scanline_records.h"

namespace rs {

enum class StepKind : std::uint8_t { stage, vertex, polygon, scanline, pixel, projection };

// The memory a recording may take unless told otherwise: 2 GiB (docs/trace-format.md).
inline constexpr std::int64_t kDefaultRecordingBudget = std::int64_t(2) << 30;

// Thrown while recording when the next record would take the timeline past its budget;
// record() catches it, and the timeline keeps the steps before it.
struct RecordingOverBudget : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A step and the records it belongs to (-1 where there is none yet).
struct StepInfo {
    StepKind kind = StepKind::stage;
    std::int64_t step = 0;
    int stage = -1;               // index into stages(): the stage this step is in
    int vertex = -1;              // index into vertices() (vertex steps)
    int projection = -1;          // index into projections() (projection steps)
    int polygon = -1;             // the polygon being filled (raster steps)
    int scanline = -1;            // the scan line being filled
    int pixel = -1;               // index into pixels() (pixel steps)
};

class Timeline {
public:
    Timeline() = default;
    explicit Timeline(const Framebuffer& cleared) { reset(cleared); }

    // Starts over from the cleared targets (target 0 first: the image), keeping the
    // memory already taken (a viewer re-recording after every change, or a benchmark,
    // then writes no new pages).
    void reset(const std::vector<Framebuffer>& cleared);
    void reset(const Framebuffer& cleared) { reset(std::vector<Framebuffer>{cleared}); }
    // The frames a recording draws into (record(), pipeline.h), kept with the timeline so
    // that the next recording of a scene of the same sizes reuses their memory instead of
    // taking new pages: one frame of each target, not counted in bytes(). A recording
    // clears them first.
    std::vector<Framebuffer>& drawnInto() { return drawnInto_; }

    // Appending, in the pipeline's order (the Recorder does this).
    void beginStage(const StageRecord& stage);
    void addVertex(const VertexRecord& r);
    void addProjection(const ProjectionRecord& r);
    void addPolygon(const PolygonRecord& r);
    // A scan line's record, written in place (as a pixel's): the slots for its head and its
    // value set (numberBytes, packed: records.h), then the commit.
    // (Inline: a recording takes one for every scan line; the room is found out of line.)
    PackedScanline nextScanline(std::size_t numberBytes) {
        if (events_.size() == events_.capacity() || scanlineCount_ == scanlineHeads_.size() ||
            scanlineNumberCount_ + numberBytes > scanlineNumbers_.size())
            roomForScanline(numberBytes);
        scanlineNumbersAt_[scanlineCount_] = scanlineNumberCount_;
        return {&scanlineHeads_[scanlineCount_], scanlineNumbers_.data() + scanlineNumberCount_};
    }
    void commitScanline(std::size_t numberBytes) {
        scanlineNumberCount_ += numberBytes;
        pushEvent(StepKind::scanline, int(scanlineCount_++));
    }
    // A pixel, written in place: the slot for its record, then the commit with its side
    // data (kept if the stage keeps side data). targets are the frames the pipeline draws
    // into, just after this pixel (the tiler's own), for checkpoints.
    PixelRecord& nextPixel() {
        if (pixelCount_ == pixels_.size()) growPixels();
        return pixels_[pixelCount_];
    }
    // The place for its fragment record, packed (records.h), in a stage that keeps them.
    std::byte* nextSide() {
        if (sideCount_ + stageSideBytes_ > sides_.size()) growSides();
        return &sides_[sideCount_];
    }
    void commitPixel(const std::vector<Framebuffer>& targets) {
        sideCount_ += stageSideBytes_;  // (0 in a stage that keeps none)
        ++pixelCount_;
        ++stepCount_;
        if (++stageTarget_->pixels == stageTarget_->nextCheckpoint) takeCheckpoint(targets);
    }
    // A run of n pixels of one scan line at once, written in place as one pixel is: n
    // slots for their records (and n places for their fragment records, each the stage's
    // bytes, one after the other), then the commit of all n. A run never passes a
    // checkpoint: pixelsBeforeCheckpoint() says how many pixels may come before the next
    // (the checkpoint is taken just after the last of them, as commitPixel takes it).
    PixelRecord* nextPixels(std::size_t n) {
        while (pixelCount_ + n > pixels_.size()) growPixels();
        return &pixels_[pixelCount_];
    }
    // (With room for kRunSlack bytes more, sink.h.)
    std::byte* nextSides(std::size_t n) {
        while (sideCount_ + n * stageSideBytes_ + kRunSlack > sides_.size()) growSides();
        return sides_.data() + sideCount_;
    }
    std::int64_t pixelsBeforeCheckpoint() const { return stageTarget_->nextCheckpoint - stageTarget_->pixels; }
    void commitPixels(std::size_t n, const std::vector<Framebuffer>& targets) {
        sideCount_ += n * stageSideBytes_;
        pixelCount_ += n;
        stepCount_ += std::int64_t(n);
        if ((stageTarget_->pixels += std::int64_t(n)) == stageTarget_->nextCheckpoint) takeCheckpoint(targets);
    }

    std::int64_t stepCount() const { return stepCount_; }
    StepInfo at(std::int64_t step) const;

    // The next (or previous) step of that kind after (before) `step`; a pixel step is
    // simply the next step. Returns stepCount() - 1 (or 0) when there is none.
    std::int64_t next(std::int64_t step, StepKind kind) const;
    std::int64_t previous(std::int64_t step, StepKind kind) const;

    // The frame of `target` just after `step` (-1: before the first step, as cleared).
    Framebuffer frameAt(std::int64_t step, int target = 0) const;
    // The same, moved from `fb` (which shows the frame after `from`) by undo or redo.
    void moveFrame(Framebuffer& fb, std::int64_t from, std::int64_t to, int target = 0) const;

    const std::vector<StageRecord>& stages() const { return stages_; }
    int targetCount() const { return int(targets_.size()); }
    // The target that holds `role`'s picture, or -1 when this recording has none.
    int target(Role role) const { return targetOf(role) < targetCount() ? targetOf(role) : -1; }
    const std::vector<VertexRecord>& vertices() const { return vertices_; }
    const std::vector<ProjectionRecord>& projections() const { return projections_; }
    const std::vector<PolygonRecord>& polygons() const { return polygons_; }
    ScanlineRecords scanlines() const {
        return {scanlineHeads_.data(), scanlineNumbersAt_.data(), scanlineNumbers_.data(), scanlineCount_};
    }
    std::span<const PixelRecord> pixels() const { return {pixels_.data(), pixelCount_}; }
    // The stage a pixel record belongs to, and its side data (none: its stage keeps none;
    // the parts the stage does not keep read as their defaults).
    int stageOfPixel(std::int64_t pixel) const;
    std::optional<FragmentRecord> side(std::int64_t pixel) const;

    // How many pixel records have a step <= step.
    std::int64_t pixelsThrough(std::int64_t step) const;
    // The step of pixel record `pixel` (-1 if there is no such record): the first step
    // whose pixelsThrough passes it.
    std::int64_t stepOfPixel(std::int64_t pixel) const;
    // Checkpoints of all targets, the cleared frames included.
    std::size_t checkpointCount() const;

    // The memory budget, in bytes (kept across reset()), the memory taken now, and whether
    // the last recording stopped at the budget (then it holds only the steps before).
    std::int64_t budget = kDefaultRecordingBudget;
    std::int64_t bytes() const;
    bool truncated() const { return truncated_; }
    // The bytes a timeline of a run with these counts takes (for a message that says how
    // much a recording would need).
    static std::int64_t bytesFor(std::int64_t events, std::int64_t vertices, std::int64_t projections, std::int64_t polygons,
                                 std::int64_t scanlines, std::int64_t scanlineNumberBytes, std::int64_t pixels,
                                 std::int64_t sideBytes, const std::vector<Framebuffer>& targets);

private:
    struct Event {
        StepKind kind;
        int stage;                // index into stages_
        int index;                // into the vector of its kind
        int polygon, scanline;    // the polygon and scan line current at this event
        std::int64_t step;        // its step number
        std::int64_t firstPixel;  // pixelCount_ when it was added
    };
    // Where each stage's pixel records (and side data) start.
    struct StageStart {
        std::int64_t firstPixel = 0;
        std::int64_t firstSide = 0;  // in bytes
    };
    // One target: its cleared frame (kept as its size and clear color, not copied) and
    // its checkpoints, a copy of the frame every `interval` of its own pixel records.
    struct Target {
        int width = 0, height = 0;
        bool color = true;
        std::array<std::uint8_t, 3> clearColor{};
        std::size_t interval = 4096;
        std::int64_t pixels = 0;               // its pixel records so far
        std::int64_t nextCheckpoint = 0;       // the count of them at which to take the next
        std::vector<std::int64_t> checkpointAt;  // the pixel index each checkpoint was taken after
        std::vector<Framebuffer> frames;       // the first checkpointCount are this recording's
        std::size_t checkpointCount = 0;
        Framebuffer cleared() const;
    };
    // The event of a step of that kind (index: into the vector of its kind), with the
    // polygon and scan line current at it. (Inline: a recording adds one for every scan line.)
    std::int64_t pushEvent(StepKind kind, int index) {
        int polygon = events_.empty() ? -1 : events_.back().polygon;
        int scanline = events_.empty() ? -1 : events_.back().scanline;
        if (kind == StepKind::stage || kind == StepKind::vertex || kind == StepKind::projection) polygon = scanline = -1;
        if (kind == StepKind::polygon) { polygon = index; scanline = -1; }
        if (kind == StepKind::scanline) scanline = index;
        append(events_, Event{kind, int(stages_.size()) - 1, index, polygon, scanline, stepCount_,
                              std::int64_t(pixelCount_)});
        return stepCount_++;
    }
    void takeCheckpoint(const std::vector<Framebuffer>& targets);
    void growPixels();
    void growSides();
    // Throws RecordingOverBudget (and marks the timeline truncated) if `more` bytes on top
    // of what it takes now would pass the budget.
    void ensureRoom(std::int64_t more);
    void roomForEvent();
    void roomForScanline(std::size_t numberBytes);
    template <class T>
    void append(std::vector<T>& records, const T& r) {
        if (records.size() == records.capacity()) ensureRoom(std::int64_t(sizeof(T)) * std::int64_t(records.size() + 16));
        records.push_back(r);
    }
    int eventAtOrBefore(std::int64_t step) const;  // -1 if none
    std::int64_t stageEnd(int stage) const;        // one past its last pixel record
    // Redo pixels [from, to) or undo pixels [to, from) of one target.
    void apply(Framebuffer& fb, int target, std::int64_t from, std::int64_t to) const;
    void undo(Framebuffer& fb, int target, std::int64_t from, std::int64_t to) const;

    std::vector<Framebuffer> drawnInto_;
    std::vector<Event> events_;
    std::vector<StageRecord> stages_;
    std::vector<StageStart> stageStarts_;
    std::vector<VertexRecord> vertices_;
    std::vector<ProjectionRecord> projections_;
    std::vector<PolygonRecord> polygons_;
    // Scan line records: the first scanlineCount_ heads are this recording's (as pixels_),
    // and each one's value set, packed, lies at its numbersAt in the first
    // scanlineNumberCount_ bytes of scanlineNumbers_.
    std::vector<ScanlineHead> scanlineHeads_;
    std::vector<std::size_t> scanlineNumbersAt_;
    std::vector<std::byte> scanlineNumbers_;
    std::size_t scanlineCount_ = 0;
    std::size_t scanlineNumberCount_ = 0;
    std::vector<PixelRecord> pixels_;  // the first pixelCount_ are this recording's
    std::size_t pixelCount_ = 0;       // (written by index: much faster than push_back here)
    std::vector<std::byte> sides_;   // packed fragment records: the first sideCount_ bytes are this recording's
    std::size_t sideCount_ = 0;
    std::vector<Target> targets_;
    bool truncated_ = false;
    Target* stageTarget_ = nullptr;  // the current stage's target
    std::size_t stageSideBytes_ = 0; // and their bytes a pixel
    std::int64_t stepCount_ = 0;
};

// A side record as a pointer, for the length of one call (null: the stage keeps none).
inline const FragmentRecord* orNull(const std::optional<FragmentRecord>& f) { return f ? &*f : nullptr; }

// The sink that fills a Timeline.
struct Recorder {
    static constexpr bool records = true;
    static constexpr bool wantsDetail = false;
    Timeline& timeline;
    const std::vector<Framebuffer>& live;  // the targets the pipeline draws into
    void stage(const StageRecord& s) { timeline.beginStage(s); }
    void vertex(const VertexRecord& r) { timeline.addVertex(r); }
    void projection(const ProjectionRecord& r) { timeline.addProjection(r); }
    void polygon(const PolygonRecord& r) { timeline.addPolygon(r); }
    // Scan line records packed (sink.h): a head and the layout's numbers.
    static constexpr bool packsScanlines = true;
    PackedScanline scanlineSlot(std::size_t numberBytes) {
        lineNumberBytes = numberBytes;
        return timeline.nextScanline(numberBytes);
    }
    void scanline() { timeline.commitScanline(lineNumberBytes); }
    PixelRecord& pixelSlot() { return timeline.nextPixel(); }
    std::byte* sideSlot() { return timeline.nextSide(); }
    void pixel(const PixelRecord&, const PixelDetail&) { timeline.commitPixel(live); }
    // Runs of pixels (sink.h): the tiler writes a scan line's records a run at a time.
    static constexpr bool runs = true;
    std::int64_t pixelsBeforeCheckpoint() const { return timeline.pixelsBeforeCheckpoint(); }
    PixelRecord* pixelSlots(int n) { return timeline.nextPixels(std::size_t(n)); }
    std::byte* sideSlots(int n) { return timeline.nextSides(std::size_t(n)); }
    void pixels(int n) { timeline.commitPixels(std::size_t(n), live); }
    std::size_t lineNumberBytes = 0;  // the packed numbers of the scan line record being written
};

}  // namespace rs
