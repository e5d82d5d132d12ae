// app/gui/playback.h: play, pause and step a session's timeline.
//
// Playing advances the current step at a steady rate (steps per second, fractional rates
// carried over between frames), so a lecturer can slow the tiler to one pixel a second
// or run a whole polygon in a blink. Stepping by kind moves to the next or previous
// pixel, scan line, polygon or stage begin, as Timeline::next and previous define them.
#pragma once

#include <cstdint>

#include "app/gui/session.h"

namespace rs::gui {

struct Playback {
    bool playing = false;         // a lesson opens paused at step 0 (space plays; --play starts playing)
    double stepsPerSecond = 240;  // the playing rate
    bool loop = false;            // start over after the last step (else pause there)
    double carry = 0;             // the fraction of a step left over from the last frame

    // Moves the session on by dt seconds of playing (nothing when paused).
    void advance(Session& session, double dt);
    // How long until the next whole step is due (a slow rate needs no 60 frames a second).
    double secondsToNextStep() const { return (1.0 - carry) / stepsPerSecond; }
};

// One step of `kind` forward (direction +1) or back (-1).
void stepBy(Session& session, StepKind kind, int direction);

// The rate slider's range, steps per second.
constexpr double kSlowestRate = 0.5;
constexpr double kFastestRate = 200000;

}  // namespace rs::gui
