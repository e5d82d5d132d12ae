// core/trace/timeline.cpp: steps, their records, and the framebuffer at any step.
#include "core/trace/timeline.h"

#include <algorithm>

namespace rs {

Timeline::Timeline(Framebuffer cleared) : building_(std::move(cleared)) {
    // A checkpoint every quarter of the image's pixels (at least 4096 records), so that
    // rebuilding a frame replays at most that many pixel records.
    interval_ = std::max<std::size_t>(4096, std::size_t(building_.width()) * building_.height() / 4);
    checkpoints_.push_back(building_);
}

std::int64_t Timeline::pushEvent(StepKind kind, int index) {
    int polygon = events_.empty() ? -1 : events_.back().polygon;
    int scanline = events_.empty() ? -1 : events_.back().scanline;
    if (kind == StepKind::stage || kind == StepKind::vertex) polygon = scanline = -1;
    if (kind == StepKind::polygon) { polygon = index; scanline = -1; }
    if (kind == StepKind::scanline) scanline = index;
    events_.push_back(Event{kind, stage_, index, polygon, scanline, stepCount_,
                            std::int64_t(pixels_.size())});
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

void Timeline::addPixel(const PixelRecord& r) {
    pixels_.push_back(r);
    ++stepCount_;
    apply(building_, std::int64_t(pixels_.size()) - 1, std::int64_t(pixels_.size()));
    if (pixels_.size() % interval_ == 0) checkpoints_.push_back(building_);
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
        if (r.flags & kDepthWritten) fb.depthAt(r.x, r.y) = r.depth;
    }
}

void Timeline::undo(Framebuffer& fb, std::int64_t from, std::int64_t to) const {
    for (std::int64_t i = from - 1; i >= to; --i) {
        const PixelRecord& r = pixels_[i];
        if (r.flags & kPixelWritten) std::copy_n(r.oldColor.data(), 3, fb.pixel(r.x, r.y));
        if (r.flags & kDepthWritten) fb.depthAt(r.x, r.y) = r.oldDepth;
    }
}

Framebuffer Timeline::frameAt(std::int64_t step) const {
    if (checkpoints_.empty()) return Framebuffer{};
    std::int64_t p = pixelsThrough(step);
    std::size_t k = std::min(std::size_t(p) / interval_, checkpoints_.size() - 1);
    Framebuffer fb = checkpoints_[k];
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
