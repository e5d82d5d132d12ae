// app/gui/soak.cpp: reopen, resize, sample, report.
#include "app/gui/soak.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace rs::gui {

double residentMB() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0;
    statm >> pages >> resident;
    return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

Soak::Soak(double seconds, std::vector<std::string> scenes) : seconds_(seconds), scenes_(std::move(scenes)) {}

bool Soak::step(Session& session, Window& window) {
    ++frames_;
    Clock::time_point now = Clock::now();
    double elapsed = std::chrono::duration<double>(now - start_).count();
    if (now >= nextSample_) {
        rssMB_.push_back(residentMB());
        nextSample_ += std::chrono::seconds(1);
    }
    if (now >= nextChange_) {
        // Every 3 s: the next example scene, opened as the Open box does, and a window
        // size from a projector's to a small laptop's.
        static const int sizes[][2] = {{1280, 800}, {1920, 1080}, {1024, 640}, {800, 600}};
        if (!session.open(scenes_[std::size_t(reopens_) % scenes_.size()])) ++failures_;
        ++reopens_;
        window.setSize(sizes[resizes_ % 4][0], sizes[resizes_ % 4][1]);
        ++resizes_;
        nextChange_ += std::chrono::seconds(3);
    }
    return elapsed < seconds_;
}

bool Soak::report() const {
    auto maxOf = [&](std::size_t from, std::size_t to) {
        double m = 0;
        for (std::size_t i = from; i < std::min(to, rssMB_.size()); ++i) m = std::max(m, rssMB_[i]);
        return m;
    };
    std::size_t n = rssMB_.size();
    double first = maxOf(0, std::min<std::size_t>(60, n)), last = maxOf(n > 60 ? n - 60 : 0, n);
    bool ok = last - first <= kSoakGrowthMB && failures_ == 0;
    std::printf("soak: %.0f s, %d frames, %d scenes reopened (%d failed), %d window resizes\n", seconds_, frames_,
                reopens_, failures_, resizes_);
    std::printf("soak: resident memory: first minute max %.1f MB, last minute max %.1f MB, overall max %.1f MB\n",
                first, last, maxOf(0, n));
    std::printf("soak: growth %.1f MB (allowed %.0f MB): %s\n", last - first, kSoakGrowthMB, ok ? "ok" : "TOO MUCH");
    return ok;
}

}  // namespace rs::gui
