// core/trace/timeline.cpp: steps, their records, and the framebuffer at any step.
#include "core/trace/timeline.h"

#include <algorithm>

namespace rs {

void Timeline::reset(const Framebuffer& cleared) {
    // A checkpoint every image's worth of pixel records (at least 4096), so that
    // rebuilding a frame replays at most that many records (about 1 ms at 640 x 480).
    std::size_t pixels = std::size_t(cleared.width()) * cleared.height();
    interval_ = std::max<std::size_t>(4096, pixels);
    events_.clear();
    vertices_.clear();
    polygons_.clear();
    scanlines_.clear();
    pixelCount_ = 0;
    if (pixels_.size() < pixels) pixels_.resize(pixels);  // about as many records as pixels
    stepCount_ = 0;
    stage_ = Stage::vertex;
    // Checkpoint 0 is the cleared frame: kept as its size and clear color, not copied.
    clearedWidth_ = cleared.width();
    clearedHeight_ = cleared.height();
    const std::uint8_t* c = cleared.color.rgb.empty() ? nullptr : cleared.color.rgb.data();
    clearColor_ = c ? std::array<std::uint8_t, 3>{c[0], c[1], c[2]} : std::array<std::uint8_t, 3>{};
    checkpointCount_ = 1;
    nextCheckpoint_ = interval_;
}

void Timeline::takeCheckpoint(const Framebuffer& now) {
    // Reuses an earlier recording's checkpoint memory where there is one.
    // checkpoints_[k - 1] holds checkpoint k (checkpoint 0 is the cleared frame).
    if (checkpointCount_ - 1 < checkpoints_.size()) checkpoints_[checkpointCount_ - 1] = now;
    else checkpoints_.push_back(now);
    ++checkpointCount_;
    nextCheckpoint_ = checkpointCount_ * interval_;
}

std::int64_t Timeline::pushEvent(StepKind kind, int index) {
    int polygon = events_.empty() ? -1 : events_.back().polygon;
    int scanline = events_.empty() ? -1 : events_.back().scanline;
    if (kind == StepKind::stage || kind == StepKind::vertex) polygon = scanline = -1;
    if (kind == StepKind::polygon) { polygon = index; scanline = -1; }
    if (kind == StepKind::scanline) scanline = index;
    events_.push_back(Event{kind, stage_, index, polygon, scanline, stepCount_,
                            std::int64_t(pixelCount_)});
    return stepCount_++;
}

void Timeline::beginStage(Stage stage) {
    stage_ = stage;
    pushEvent(StepKind::stage, int(stage));
}

void Timeline::addVertex(const VertexRecord& r) {
    vertices_.push_back(r);
    pushEvent(StepKind::vertex, int(vertices_.size()) - 1);
}

void Timeline::addPolygon(const PolygonRecord& r) {
    polygons_.push_back(r);
    pushEvent(StepKind::polygon, int(polygons_.size()) - 1);
}

void Timeline::addScanline(const ScanlineRecord& r) {
    scanlines_.push_back(r);
    pushEvent(StepKind::scanline, int(scanlines_.size()) - 1);
}

void Timeline::commitPixel(const Framebuffer& now) {
    ++pixelCount_;
    ++stepCount_;
    if (pixelCount_ == nextCheckpoint_) takeCheckpoint(now);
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

void Timeline::apply(Framebuffer& fb, std::int64_t from, std::int64_t to) const {
    for (std::int64_t i = from; i < to; ++i) {
        const PixelRecord& r = pixels_[i];
        if (r.flags & kPixelWritten) std::copy_n(r.newColor.data(), 3, fb.pixel(r.x, r.y));
        if (r.flags & kDepthWritten) fb.depthAt(r.x, r.y) = r.depth();
    }
}

void Timeline::undo(Framebuffer& fb, std::int64_t from, std::int64_t to) const {
    for (std::int64_t i = from - 1; i >= to; --i) {
        const PixelRecord& r = pixels_[i];
        if (r.flags & kPixelWritten) std::copy_n(r.oldColor.data(), 3, fb.pixel(r.x, r.y));
        if (r.flags & kDepthWritten) fb.depthAt(r.x, r.y) = r.oldDepth();
    }
}

Framebuffer Timeline::frameAt(std::int64_t step) const {
    if (checkpointCount_ == 0) return Framebuffer{};
    std::int64_t p = pixelsThrough(step);
    std::size_t k = std::min(std::size_t(p) / interval_, checkpointCount_ - 1);
    Framebuffer fb = k == 0 ? Framebuffer(clearedWidth_, clearedHeight_, clearColor_) : checkpoints_[k - 1];
    apply(fb, std::int64_t(k * interval_), p);
    return fb;
}

void Timeline::moveFrame(Framebuffer& fb, std::int64_t from, std::int64_t to) const {
    std::int64_t pf = pixelsThrough(from), pt = pixelsThrough(to);
    if (std::abs(pt - pf) > std::int64_t(interval_)) fb = frameAt(to);
    else if (pt > pf) apply(fb, pf, pt);
    else undo(fb, pf, pt);
}

}  // namespace rs
