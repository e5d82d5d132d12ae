// core/pipeline/workers.cpp: the kept helper threads (workers.h).
#include "core/pipeline/workers.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace rs {

namespace {

#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
constexpr bool kThreads = false;  // the browser's page (docs/web.md): no std::thread to start
#else
constexpr bool kThreads = true;
#endif

// How long a helper spins for the next job before it sleeps: long enough to span the gap
// between two frames' jobs in a benchmark (or a frame's two stages), so that a helper is
// seldom woken from sleep (a woken thread can be put on the waking thread's own core, and
// then the two parts run one after the other).
constexpr auto kSpinFor = std::chrono::milliseconds(2);

inline void pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

class Helpers {
public:
    ~Helpers() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
            ++generation_;
        }
        wake_.notify_all();
        for (std::thread& t : threads_) t.join();
    }

    // false: another caller holds the helpers.
    bool run(int parts, const std::function<void(int)>& part) {
        std::unique_lock<std::mutex> use(inUse_, std::try_to_lock);
        if (!use.owns_lock()) return false;
        while (int(threads_.size()) < parts - 1) {  // (a new helper waits for the job about to be posted)
            int index = int(threads_.size()) + 1;
            unsigned before = generation_.load(std::memory_order_acquire);
            threads_.emplace_back([this, index, before] { loop(index, before); });
        }
        error_ = nullptr;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            part_ = &part;
            parts_ = parts;
            remaining_.store(parts - 1, std::memory_order_relaxed);
            generation_.fetch_add(1, std::memory_order_release);
        }
        wake_.notify_all();
        std::exception_ptr mine;
        try {
            part(0);
        } catch (...) {
            mine = std::current_exception();
        }
        for (int spins = 0; remaining_.load(std::memory_order_acquire) > 0; ++spins) {
            pause();
            if (spins % 64 == 63) std::this_thread::yield();
        }
        if (mine) std::rethrow_exception(mine);
        if (error_) std::rethrow_exception(error_);
        return true;
    }

private:
    void loop(int index, unsigned seen) {
        for (;;) {
            // Wait for the next job: spin a while, then sleep.
            const auto until = std::chrono::steady_clock::now() + kSpinFor;
            for (int spins = 0; generation_.load(std::memory_order_acquire) == seen; ++spins) {
                pause();
                if (spins % 64 == 63) {
                    // (a thread woken onto a busy core gives it back at once)
                    std::this_thread::yield();
                    if (std::chrono::steady_clock::now() > until) break;
                }
            }
            if (generation_.load(std::memory_order_acquire) == seen) {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != seen; });
            }
            // The job's generation, part and parts, read together (the caller sets them
            // together): a helper that missed a job it had no part in takes the next.
            const std::function<void(int)>* part;
            int parts;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                if (stop_) return;
                seen = generation_.load(std::memory_order_relaxed);
                part = part_;
                parts = parts_;
            }
            if (index < parts) {
                try {
                    (*part)(index);
                } catch (...) {
                    std::lock_guard<std::mutex> lock(mutex_);
                    if (!error_) error_ = std::current_exception();
                }
                remaining_.fetch_sub(1, std::memory_order_acq_rel);
            }
        }
    }

    std::mutex inUse_;  // held by the caller whose job runs
    std::mutex mutex_;
    std::condition_variable wake_;
    std::vector<std::thread> threads_;
    std::atomic<unsigned> generation_{0};
    std::atomic<int> remaining_{0};
    const std::function<void(int)>* part_ = nullptr;
    int parts_ = 0;
    bool stop_ = false;
    std::exception_ptr error_;
};

}  // namespace

void runParts(int parts, const std::function<void(int)>& part) {
    if (parts < 1 || parts > kMaxParts)
        throw std::invalid_argument("runParts: " + std::to_string(parts) + " parts (1 to " + std::to_string(kMaxParts) + ")");
    if constexpr (kThreads) {
        static Helpers helpers;
        if (parts > 1 && helpers.run(parts, part)) return;
    }
    for (int i = 0; i < parts; ++i) part(i);
}

}  // namespace rs
