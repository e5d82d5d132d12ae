// app/gui/playback.cpp: the playing rate and stepping by kind.
#include "app/gui/playback.h"

#include <cmath>

namespace rs::gui {

void Playback::advance(Session& session, double dt) {
    if (!playing) return;
    if (session.step() >= session.lastStep()) {
        if (!loop) {
            playing = false;
            return;
        }
        session.moveTo(-1);
    }
    // Whole steps this frame; the rest waits for the next frame.
    carry += stepsPerSecond * dt;
    double whole = std::floor(carry);
    carry -= whole;
    if (whole > 0) session.moveTo(session.step() + std::int64_t(whole));
}

void stepBy(Session& session, StepKind kind, int direction) {
    const Timeline& t = session.timeline();
    if (t.stepCount() == 0) return;
    std::int64_t now = session.step();
    if (direction > 0) {
        session.moveTo(t.next(now, kind));
    } else if (kind == StepKind::pixel || now <= 0) {
        session.moveTo(now - 1);
    } else {
        session.moveTo(t.previous(now, kind));
    }
}

}  // namespace rs::gui
