// core/trace/timeline.cpp: steps, their records, and the frame of any target at any step.
#include "core/trace/timeline.h"

#include <algorithm>
#include <string>

#include "core/scene/scene.h"

namespace rs {

static_assert(kMaxImageSide <= kMaxRecordedRows, "every image a scene can ask for can be recorded");

Framebuffer Timeline::Target::cleared() const {
    return color ? Framebuffer(width, height, clearColor) : Framebuffer::depthOnly(width, height);
}

void Timeline::reset(const std::vector<Framebuffer>& cleared) {
    // (A pixel record's y has 13 bits: records.h. Refused before anything is changed.)
    for (const Framebuffer& fb : cleared)
        if (fb.height() > kMaxRecordedRows)
            throw std::invalid_argument("a recording's target is " + std::to_string(fb.height()) + " rows high; at most " +
                                        std::to_string(kMaxRecordedRows) + " can be recorded");
    events_.clear();
    stages_.clear();
    stageStarts_.clear();
    vertices_.clear();
    projections_.clear();
    polygons_.clear();
    scanlineCount_ = 0;
    scanlineNumberCount_ = 0;
    pixelCount_ = 0;
    sideCount_ = 0;
    stepCount_ = 0;
    truncated_ = false;
    stageTarget_ = nullptr;
    stageSideBytes_ = 0;
    // Each target: checkpoint 0 is the cleared frame, kept as its size and clear color.
    // A checkpoint every image's worth of the target's pixel records (at least 4096), so
    // that rebuilding a frame replays at most that many (about 1 ms at 640 x 480).
    targets_.resize(cleared.size());
    for (std::size_t t = 0; t < cleared.size(); ++t) {
        const Framebuffer& fb = cleared[t];
        Target& target = targets_[t];
        target.width = fb.width();
        target.height = fb.height();
        target.color = fb.hasColor();
        const std::uint8_t* c = target.color ? fb.color.rgb.data() : nullptr;
        target.clearColor = c ? std::array<std::uint8_t, 3>{c[0], c[1], c[2]} : std::array<std::uint8_t, 3>{};
        target.interval = std::max<std::size_t>(4096, std::size_t(fb.width()) * fb.height());
        target.pixels = 0;
        target.nextCheckpoint = std::int64_t(target.interval);
        target.checkpointCount = 0;
        target.checkpointAt.clear();
    }
    // Room for records is taken as they arrive (doubling), not for the whole image at once.
}

void Timeline::ensureRoom(std::int64_t more) {
    if (bytes() + more <= budget) return;
    truncated_ = true;
    throw RecordingOverBudget("the recording reached its memory budget");
}

void Timeline::roomForEvent() {
    // Checked before a record is appended, so that a stop at the budget never leaves a
    // record without its event.
    if (events_.size() == events_.capacity()) ensureRoom(std::int64_t(sizeof(Event)) * std::int64_t(events_.size() + 16));
}

void Timeline::growPixels() {
    std::size_t more = std::max<std::size_t>(pixels_.size(), 1 << 16);
    ensureRoom(std::int64_t(more * sizeof(PixelRecord)));
    pixels_.resize(pixels_.size() + more);
}

void Timeline::growSides() {
    std::size_t more = std::max<std::size_t>(sides_.size(), std::size_t(1) << 20);
    ensureRoom(std::int64_t(more));
    sides_.resize(sides_.size() + more);
}

std::int64_t Timeline::bytes() const {
    std::int64_t b = std::int64_t(pixels_.size() * sizeof(PixelRecord) + sides_.size() +
                                  events_.capacity() * sizeof(Event) + vertices_.capacity() * sizeof(VertexRecord) +
                                  projections_.capacity() * sizeof(ProjectionRecord) +
                                  polygons_.capacity() * sizeof(PolygonRecord) +
                                  scanlineHeads_.size() * sizeof(ScanlineHead) +
                                  scanlineNumbersAt_.size() * sizeof(std::size_t) + scanlineNumbers_.size());
    for (const Target& t : targets_)
        for (const Framebuffer& f : t.frames) b += std::int64_t(f.color.rgb.capacity() + f.depth.capacity() * 4);
    return b;
}

std::int64_t Timeline::bytesFor(std::int64_t events, std::int64_t vertices, std::int64_t projections, std::int64_t polygons,
                                std::int64_t scanlines, std::int64_t scanlineNumberBytes, std::int64_t pixels,
                                std::int64_t sideBytes, const std::vector<Framebuffer>& targets) {
    std::int64_t b = events * std::int64_t(sizeof(Event)) + vertices * std::int64_t(sizeof(VertexRecord)) +
                     projections * std::int64_t(sizeof(ProjectionRecord)) +
                     polygons * std::int64_t(sizeof(PolygonRecord)) +
                     scanlines * std::int64_t(sizeof(ScanlineHead) + sizeof(std::size_t)) + scanlineNumberBytes +
                     pixels * std::int64_t(sizeof(PixelRecord)) + sideBytes;
    // A checkpoint per image's worth of pixel records (at most: assuming they all hit one target).
    for (const Framebuffer& f : targets) {
        std::int64_t frame = std::int64_t(f.color.rgb.size() + f.depth.size() * 4);
        std::int64_t interval = std::max<std::int64_t>(4096, std::int64_t(f.width()) * f.height());
        b += pixels / interval * frame;
    }
    return b;
}

void Timeline::beginStage(const StageRecord& stage) {
    roomForEvent();
    stages_.push_back(stage);
    stageStarts_.push_back(StageStart{std::int64_t(pixelCount_), std::int64_t(sideCount_)});
    stageTarget_ = &targets_[stage.target];
    stageSideBytes_ = fragmentBytes(stage.pixelSides, stage.layout);
    pushEvent(StepKind::stage, int(stages_.size()) - 1);
}

void Timeline::addVertex(const VertexRecord& r) {
    roomForEvent();
    append(vertices_, r);
    pushEvent(StepKind::vertex, int(vertices_.size()) - 1);
}

void Timeline::addProjection(const ProjectionRecord& r) {
    roomForEvent();
    append(projections_, r);
    pushEvent(StepKind::projection, int(projections_.size()) - 1);
}

void Timeline::addPolygon(const PolygonRecord& r) {
    roomForEvent();
    append(polygons_, r);
    pushEvent(StepKind::polygon, int(polygons_.size()) - 1);
}

// (Scan-line records are kept from recording to recording, as pixel records are, and
// written over: a recording's line (raster/scan_line.h, packedLineFor) sets every number a
// reader reads.)
void Timeline::roomForScanline(std::size_t numberBytes) {
    roomForEvent();
    if (scanlineCount_ == scanlineHeads_.size()) {
        std::size_t more = std::max<std::size_t>(scanlineHeads_.size(), 1024);
        ensureRoom(std::int64_t(more * (sizeof(ScanlineHead) + sizeof(std::size_t))));
        scanlineHeads_.resize(scanlineHeads_.size() + more);
        scanlineNumbersAt_.resize(scanlineHeads_.size());
    }
    if (scanlineNumberCount_ + numberBytes > scanlineNumbers_.size()) {
        std::size_t more = std::max({scanlineNumbers_.size(), numberBytes, std::size_t(1) << 16});
        ensureRoom(std::int64_t(more));
        scanlineNumbers_.resize(scanlineNumbers_.size() + more);
    }
}

void Timeline::takeCheckpoint(const std::vector<Framebuffer>& live) {
    // A copy of the stage's target, reusing an earlier recording's checkpoint memory
    // where there is one.
    const StageRecord& stage = stages_.back();
    Target& target = *stageTarget_;
    target.nextCheckpoint += std::int64_t(target.interval);
    if (target.checkpointCount >= target.frames.size())
        ensureRoom(std::int64_t(live[stage.target].color.rgb.size() + live[stage.target].depth.size() * 4));
    if (target.checkpointCount < target.frames.size()) target.frames[target.checkpointCount] = live[stage.target];
    else target.frames.push_back(live[stage.target]);
    target.checkpointAt.push_back(std::int64_t(pixelCount_));
    ++target.checkpointCount;
}

int Timeline::eventAtOrBefore(std::int64_t step) const {
    auto it = std::upper_bound(events_.begin(), events_.end(), step,
                               [](std::int64_t s, const Event& e) { return s < e.step; });
    return int(it - events_.begin()) - 1;
}

StepInfo Timeline::at(std::int64_t step) const {
    StepInfo info;
    info.step = step;
    int e = eventAtOrBefore(step);
    if (e < 0) return info;
    const Event& event = events_[e];
    info.stage = event.stage;
    info.polygon = event.polygon;
    info.scanline = event.scanline;
    if (event.step == step) {
        info.kind = event.kind;
        if (event.kind == StepKind::vertex) info.vertex = event.index;
        if (event.kind == StepKind::projection) info.projection = event.index;
    } else {
        info.kind = StepKind::pixel;
        info.pixel = int(event.firstPixel + (step - event.step - 1));
    }
    return info;
}

std::int64_t Timeline::next(std::int64_t step, StepKind kind) const {
    std::int64_t last = std::max<std::int64_t>(0, stepCount_ - 1);
    if (kind == StepKind::pixel) return std::min(step + 1, last);
    for (std::size_t e = std::size_t(eventAtOrBefore(step) + 1); e < events_.size(); ++e)
        if (events_[e].kind == kind) return events_[e].step;
    return last;
}

std::int64_t Timeline::previous(std::int64_t step, StepKind kind) const {
    if (kind == StepKind::pixel) return std::max<std::int64_t>(step - 1, 0);
    for (int e = eventAtOrBefore(step); e >= 0; --e)
        if (events_[e].kind == kind && events_[e].step < step) return events_[e].step;
    return 0;
}

std::int64_t Timeline::pixelsThrough(std::int64_t step) const {
    if (step < 0) return 0;
    step = std::min(step, stepCount_ - 1);
    int e = eventAtOrBefore(step);
    if (e < 0) return 0;
    return events_[e].firstPixel + (step - events_[e].step);
}

std::int64_t Timeline::stepOfPixel(std::int64_t pixel) const {
    if (pixel < 0 || pixel >= std::int64_t(pixelCount_)) return -1;
    std::int64_t lo = 0, hi = stepCount_ - 1;  // pixelsThrough(hi) > pixel
    while (lo < hi) {
        std::int64_t mid = lo + (hi - lo) / 2;
        if (pixelsThrough(mid) > pixel) hi = mid;
        else lo = mid + 1;
    }
    return lo;
}

std::int64_t Timeline::stageEnd(int stage) const {
    return stage + 1 < int(stages_.size()) ? stageStarts_[stage + 1].firstPixel : std::int64_t(pixelCount_);
}

int Timeline::stageOfPixel(std::int64_t pixel) const {
    auto it = std::upper_bound(stageStarts_.begin(), stageStarts_.end(), pixel,
                               [](std::int64_t p, const StageStart& s) { return p < s.firstPixel; });
    return int(it - stageStarts_.begin()) - 1;
}

std::optional<FragmentRecord> Timeline::side(std::int64_t pixel) const {
    int s = stageOfPixel(pixel);
    if (s < 0 || !stages_[s].pixelSides) return std::nullopt;
    std::size_t at = std::size_t(stageStarts_[s].firstSide) +
                     std::size_t(pixel - stageStarts_[s].firstPixel) * fragmentBytes(stages_[s].pixelSides, stages_[s].layout);
    return unpackFragment(&sides_[at], stages_[s].pixelSides, stages_[s].layout);
}

std::size_t Timeline::checkpointCount() const {
    std::size_t n = 0;
    for (const Target& t : targets_) n += 1 + t.checkpointCount;
    return n;
}

void Timeline::apply(Framebuffer& fb, int target, std::int64_t from, std::int64_t to) const {
    for (int s = 0; s < int(stages_.size()); ++s) {
        if (stages_[s].target != target) continue;
        std::int64_t lo = std::max(from, stageStarts_[s].firstPixel), hi = std::min(to, stageEnd(s));
        for (std::int64_t i = lo; i < hi; ++i) {
            const PixelRecord& r = pixels_[i];
            if ((r.flags & kPixelWritten) && fb.hasColor()) std::copy_n(r.newColor.data(), 3, fb.pixel(r.x, r.y));
            if (r.flags & kDepthWritten) fb.depthAt(r.x, r.y) = r.depth();
        }
    }
}

void Timeline::undo(Framebuffer& fb, int target, std::int64_t from, std::int64_t to) const {
    for (int s = int(stages_.size()) - 1; s >= 0; --s) {
        if (stages_[s].target != target) continue;
        std::int64_t lo = std::max(to, stageStarts_[s].firstPixel), hi = std::min(from, stageEnd(s));
        for (std::int64_t i = hi - 1; i >= lo; --i) {
            const PixelRecord& r = pixels_[i];
            if ((r.flags & kPixelWritten) && fb.hasColor()) std::copy_n(r.oldColor.data(), 3, fb.pixel(r.x, r.y));
            if (r.flags & kDepthWritten) fb.depthAt(r.x, r.y) = r.oldDepth();
        }
    }
}

Framebuffer Timeline::frameAt(std::int64_t step, int target) const {
    if (target < 0 || target >= int(targets_.size())) return Framebuffer{};
    const Target& t = targets_[target];
    std::int64_t p = pixelsThrough(step);
    // The last checkpoint at or before p, then the pixels since.
    auto it = std::upper_bound(t.checkpointAt.begin(), t.checkpointAt.begin() + std::ptrdiff_t(t.checkpointCount), p);
    std::size_t k = std::size_t(it - t.checkpointAt.begin());
    Framebuffer fb = k == 0 ? t.cleared() : t.frames[k - 1];
    apply(fb, target, k == 0 ? 0 : t.checkpointAt[k - 1], p);
    return fb;
}

void Timeline::moveFrame(Framebuffer& fb, std::int64_t from, std::int64_t to, int target) const {
    if (target < 0 || target >= int(targets_.size())) return;
    std::int64_t pf = pixelsThrough(from), pt = pixelsThrough(to);
    if (std::abs(pt - pf) > std::int64_t(targets_[target].interval)) fb = frameAt(to, target);
    else if (pt > pf) apply(fb, target, pf, pt);
    else undo(fb, target, pf, pt);
}

}  // namespace rs
