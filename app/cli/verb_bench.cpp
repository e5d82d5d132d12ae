// app/cli/verb_bench.cpp: `rasterstep-cli bench SCENE.json [--frames N]`: megapixels per
// second of core's fast path (on one thread, and on one per processor), of the
// recorder, and of glref under OSMesa (llvmpipe) with
// LP_NUM_THREADS=1 and with its default threads, all on the same scene in one run;
// medians of N frames, and their ratios. One JSON object.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "app/cli/record_json.h"
#include "app/cli/scene_options.h"
#include "app/cli/verbs.h"
#include "app/glref/osmesa_context.h"
#include "core/pipeline/pipeline.h"

namespace rs::cli {

namespace {
struct BenchOptions {
    SceneOptions scene;
    int frames = 20;  // frames timed per renderer (after 2 untimed warm-up frames)
    int budgetMB = int(kDefaultRecordingBudget >> 20);  // the recorder's memory budget
};

// The median time of one frame, in seconds.
double medianSeconds(int frames, const std::function<void()>& frame) {
    frame();
    frame();  // warm-up: llvmpipe compiles its shaders on the first draws
    std::vector<double> times;
    for (int i = 0; i < frames; ++i) {
        auto start = std::chrono::steady_clock::now();
        frame();
        times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

// glref under OSMesa with llvmpipe's threads set (or not) by LP_NUM_THREADS. Mesa reads
// LP_NUM_THREADS once per process, when it makes its first context, so each setting
// runs in a forked copy of this process (same scene, same memory) that reports back
// through a pipe.
double glrefSeconds(const Scene& scene, int frames, const char* threads) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("bench: cannot make a pipe");
    pid_t child = fork();
    if (child < 0) throw std::runtime_error("bench: cannot fork");
    if (child == 0) {
        close(fds[0]);
        if (threads) setenv("LP_NUM_THREADS", threads, 1);
        else unsetenv("LP_NUM_THREADS");
        double seconds = -1;
        try {
            glref::OsmesaRenderer renderer;
            seconds = medianSeconds(frames, [&] { renderer.drawOnly(scene); });
        } catch (...) {
        }
        ssize_t written = write(fds[1], &seconds, sizeof seconds);
        _exit(written == sizeof seconds ? 0 : 1);
    }
    close(fds[1]);
    double seconds = -1;
    ssize_t got = read(fds[0], &seconds, sizeof seconds);
    close(fds[0]);
    int status = 0;
    waitpid(child, &status, 0);
    if (got != sizeof seconds || seconds < 0) throw std::runtime_error("bench: the llvmpipe run failed");
    return seconds;
}
}  // namespace

Action addBenchVerb(CLI::App& app) {
    auto options = std::make_shared<BenchOptions>();
    CLI::App* verb = app.add_subcommand("bench", "Time core's fast path, the recorder and llvmpipe on one scene (JSON)");
    addSceneOptions(verb, options->scene);
    verb->add_option("--frames", options->frames, "Frames timed per renderer (median reported)")->check(CLI::Range(1, 10000));
    verb->add_option("--budget", options->budgetMB, "Memory the recorder may take, in MB (default 2048)")
        ->check(CLI::Range(1, 1 << 20));
    return [options]() {
        Scene scene = loadWithOptions(options->scene);
        const char* userThreads = std::getenv("LP_NUM_THREADS");
        std::string keep = userThreads ? userThreads : "";
        double megapixels = double(scene.width) * scene.height / 1e6;
        std::size_t pixelRecords = 0, checkpoints = 0;

        double fast = medianSeconds(options->frames, [&] { render(scene, 1); });
        int threads = int(std::min(8u, std::max(1u, std::thread::hardware_concurrency())));
        double fastThreads = medianSeconds(options->frames, [&] { render(scene, threads); });
        // The recorder as a viewer runs it: re-recording into the same timeline, within its budget.
        Timeline timeline;
        timeline.budget = std::int64_t(options->budgetMB) << 20;
        record(scene, timeline);
        if (timeline.truncated())
            throw std::runtime_error(options->scene.scene + ": " + budgetMessage(scene, timeline) +
                                     "; lower --size, raise --budget, or trace it with --count, --from or --summary, "
                                     "which keep no recording");
        double recorded = medianSeconds(options->frames, [&] { record(scene, timeline); });
        pixelRecords = timeline.pixels().size();
        checkpoints = timeline.checkpointCount();
        double glOne = glrefSeconds(scene, options->frames, "1");
        double glDefault = glrefSeconds(scene, options->frames, userThreads ? keep.c_str() : nullptr);

        auto mps = [&](double seconds) { return megapixels / seconds; };
        Json j{{"scene", options->scene.scene},
               {"size", Json::array({scene.width, scene.height})},
               {"shading", shadingName(scene.shading)},
               {"frames", options->frames},
               {"hardwareThreads", std::thread::hardware_concurrency()},
               {"coreThreads", threads},
               {"megapixelsPerSecond", Json{{"core", mps(fast)}, {"coreThreads", mps(fastThreads)},
                                            {"recorder", mps(recorded)}, {"llvmpipe1", mps(glOne)},
                                            {"llvmpipeDefault", mps(glDefault)}}},
               {"medianMilliseconds", Json{{"core", fast * 1e3}, {"coreThreads", fastThreads * 1e3},
                                           {"recorder", recorded * 1e3}, {"llvmpipe1", glOne * 1e3},
                                           {"llvmpipeDefault", glDefault * 1e3}}},
               // Speed-ups: above 1, core is the faster. core and llvmpipe1 use one thread each.
               {"ratios", Json{{"coreOverLlvmpipe1", glOne / fast},
                               {"coreThreadsOverLlvmpipe1", glOne / fastThreads},
                               {"coreThreadsOverLlvmpipeDefault", glDefault / fastThreads},
                               {"recorderTimeOverCore", recorded / fast}}},
               {"recorder", Json{{"pixelRecords", pixelRecords},
                                 {"bytesPerPixelRecord", sizeof(PixelRecord)},
                                 {"checkpoints", checkpoints}}}};
        std::cout << j.dump(2) << "\n";
        return 0;
    };
}

}  // namespace rs::cli
