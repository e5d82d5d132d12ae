// app/gui/soak.h: a long class, compressed: `rasterstep --soak SECONDS` plays the example
// scenes in a loop, reopening one and resizing the window every few seconds, and samples
// the process's resident memory once a second. At the end it prints what it saw and
// exits 1 if the memory grew by more than kSoakGrowthMB from the first minute to the last
// (docs/app.md, "Soak"). Nothing here draws: main.cpp's loop calls step() once a frame.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "app/gui/session.h"
#include "app/gui/window.h"

namespace rs::gui {

inline constexpr double kSoakGrowthMB = 64;  // allowed growth, first minute to last

class Soak {
public:
    Soak(double seconds, std::vector<std::string> scenes);
    // After each frame: reopens and resizes when due, samples memory; false when done.
    bool step(Session& session, Window& window);
    // The figures, one line each; true if the memory stayed within its bound.
    bool report() const;

private:
    using Clock = std::chrono::steady_clock;
    double seconds_;
    std::vector<std::string> scenes_;
    Clock::time_point start_ = Clock::now(), nextChange_ = start_, nextSample_ = start_;
    int frames_ = 0, reopens_ = 0, resizes_ = 0, failures_ = 0;
    std::vector<double> rssMB_;  // one sample a second
};

// The process's resident memory, in MB (from /proc/self/statm).
double residentMB();

}  // namespace rs::gui
