// core/pipeline/workers.h: the helper threads the fast path fills its bands on.
//
// Starting a thread for every frame cost more than the frame gained here: a new thread
// begins on its parent's core and is moved off it only later, and on this machine that
// took 0.6 to 2.8 ms a frame (two threads each computing 3 ms took 5.6 to 7.8 ms when one
// was started per frame, 5.05 ms when it was kept). So the helpers are started once, on
// first use, and kept; between jobs a helper spins (yielding its core to any other thread
// that wants it) for 2 ms, since a benchmark's next frame comes at once, then sleeps until
// the next job. (A process that forks must not call runParts in the child: the helpers
// are not there.)
#pragma once

#include <functional>

namespace rs {

// Runs part(0), part(1), ..., part(parts - 1), part 0 on the calling thread and each other
// part on a helper thread of its own, and returns when all are done (rethrowing the first
// exception a part threw). Where another caller is using the helpers, or the build has no
// threads, the parts run one after another on the calling thread (so part(i) must not
// wait for part(j)). parts is 1 to kMaxParts (std::invalid_argument otherwise).
inline constexpr int kMaxParts = 8;
void runParts(int parts, const std::function<void(int)>& part);

}  // namespace rs
