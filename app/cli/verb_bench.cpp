// app/cli/verb_bench.cpp: `rasterstep-cli bench SCENE.json [--frames N]`: megapixels per
// second of core's fast path (on one thread, and on one per processor), of the
// recorder, and of glref under OSMesa (llvmpipe) with
// LP_NUM_THREADS=1 and with its default threads, all on the same scene in one run;
// medians of N frames, and their ratios. Core draws into targets kept from frame to frame,
// as llvmpipe draws into its kept buffer, and clears them each frame. One JSON object. With --suite, every class of
// scene the speed work is judged on (docs/performance.md), each on core with one thread
// and two and on llvmpipe with one and its default, in one table.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <cstdio>
#include <iostream>
#include <random>
#include <stdexcept>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "app/cli/record_json.h"
#include "app/cli/scene_options.h"
#include "app/cli/verbs.h"
#include "app/glref/osmesa_context.h"
#include "core/io/files.h"
#include "core/io/scene_json.h"
#include "core/pipeline/pipeline.h"

namespace rs::cli {

namespace {
struct BenchOptions {
    SceneOptions scene;
    int frames = 20;  // frames timed per renderer (after 2 untimed warm-up frames)
    int budgetMB = int(kDefaultRecordingBudget >> 20);  // the recorder's memory budget
    bool suite = false;              // --suite: every class of scene instead of one
    std::vector<std::string> only;   // with --suite: only these classes
    bool markdown = false;           // with --suite: a Markdown table instead of JSON
};

// The median time of one frame, in seconds.
double medianSeconds(int frames, const std::function<void()>& frame) {
    // Warm-up: llvmpipe compiles its shaders on the first draws, and threads just started
    // (core's helpers, llvmpipe's) begin on the core of the thread that started them and
    // are spread over the cores only after some milliseconds: two frames, and frames
    // for 200 ms.
    auto warm = std::chrono::steady_clock::now();
    for (int i = 0; i < 2 || std::chrono::steady_clock::now() - warm < std::chrono::milliseconds(200); ++i) frame();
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
// llvmpipe with its default threads: the user's LP_NUM_THREADS where one is set, else Mesa's own.
double glrefDefaultSeconds(const Scene& scene, int frames) {
    const char* user = std::getenv("LP_NUM_THREADS");
    std::string keep = user ? user : "";
    return glrefSeconds(scene, frames, user ? keep.c_str() : nullptr);
}

// A shipped scene, edited as JSON before it is read (a size, a resolution, segments).
template <class Edit>
Scene shipped(const std::string& file, Edit edit) {
    std::string path = assetsDirectory() + "/scenes/" + file;
    Json j = Json::parse(readTextFile(path, "scene"));
    edit(j);
    return parseScene(j.dump(), path);
}
Scene shipped(const std::string& file) {
    return shipped(file, [](Json&) {});
}

// Screen polygons, given as triangles: corners (x, y) in pixels, a color each.
Scene screenTriangles(int width, int height, const std::vector<std::array<double, 6>>& triangles) {
    Json objects = Json::array();
    std::size_t i = 0;
    for (const auto& t : triangles) {
        double r = double(i % 7) / 6, g = double(i % 5) / 4, b = double(i % 3) / 2;
        objects.push_back(Json{{"shape", "screen"},
                               {"vertices", Json::array({Json::array({t[0], t[1]}), Json::array({t[2], t[3]}),
                                                         Json::array({t[4], t[5]})})},
                               {"colors", Json::array({Json::array({r, g, b}), Json::array({g, b, r}),
                                                       Json::array({b, r, g})})}});
        ++i;
    }
    Json j{{"width", width}, {"height", height}, {"shading", "gouraud"}, {"objects", objects}};
    return parseScene(j.dump(), assetsDirectory() + "/scenes/suite.json");
}

// 2,000 slivers 1.5 pixels wide and 150 tall, across a 640 x 480 image.
Scene slivers() {
    std::vector<std::array<double, 6>> t;
    for (int i = 0; i < 2000; ++i) {
        double x = 10 + (i * 37) % 600 + 0.25 * (i % 4), y = 10 + (i * 53) % 310;
        t.push_back({x, y, x + 1.5, y, x + 0.75, y + 150});
    }
    return screenTriangles(640, 480, t);
}

// 100,000 small triangles (sides up to 6 pixels), at random (a fixed seed) over 1024 x 1024.
Scene smallTriangles() {
    std::mt19937 random(26);
    std::uniform_real_distribution<double> at(0, 1018), side(1, 6);
    std::vector<std::array<double, 6>> t;
    for (int i = 0; i < 100000; ++i) {
        double x = at(random), y = at(random);
        t.push_back({x, y, x + side(random), y + side(random) * 0.3, x + side(random) * 0.4, y + side(random)});
    }
    return screenTriangles(1024, 1024, t);
}

// A quad seen in perspective, tilted, filling all 1024 x 1024 pixels (two triangles).
Scene fullScreenQuad() {
    Json j{{"width", 1024}, {"height", 1024}, {"shading", "gouraud"},
           {"camera", Json{{"eye", {0, 0, 1}}, {"look", {0, 0, 0}}, {"up", {0, 1, 0}}, {"viewAngle", 90}}},
           {"objects", Json::array({Json{{"shape", "quad"}, {"scale", 6}, {"rotate", {25, 1, 0, 0}},
                                         {"color", {0.8, 0.5, 0.2}}}})}};
    return parseScene(j.dump(), assetsDirectory() + "/scenes/suite.json");
}

// The classes of scene the speed work is judged on (issue 26), each made when it is timed.
struct SuiteScene {
    const char* name;  // for --only
    const char* what;  // for the table
    std::function<Scene()> make;
};

std::vector<SuiteScene> suiteScenes() {
    auto size = [](int w, int h) { return [w, h](Json& j) { j["width"] = w, j["height"] = h; }; };
    auto resolution = [](int n) { return [n](Json& j) { j["shadows"]["resolution"] = n; }; };
    return {
        {"teapot", "teapot, Gouraud + depth, 1024 x 1024", [=] { return shipped("teapot.json", size(1024, 1024)); }},
        {"slivers", "2,000 slivers 1.5 px wide, 640 x 480", slivers},
        {"small-triangles", "100,000 small random triangles, 1024 x 1024", smallTriangles},
        {"full-screen-quad", "a full-screen perspective quad, 1024 x 1024", fullScreenQuad},
        {"textured-cube", "textured cube (decal, nearest), 640 x 480", [] { return shipped("textured-cube.json"); }},
        {"textured-cube-modulate", "textured cube, modulate + specular apart",
         [] { return shipped("textured-cube-modulate.json"); }},
        {"topic3", "Topic 3's scene", [] { return shipped("topic3-textures.json"); }},
        {"sphere-128", "lit sphere, 128 segments, 640 x 480", [] {
             return shipped("lit-sphere.json", [](Json& j) {
                 j["width"] = 640, j["height"] = 480;
                 j["objects"][0]["segments"] = 128;
             });
         }},
        {"shadow-buffer-2048", "shadow buffer scene, buffer 2048", [=] { return shipped("shadow-buffer.json", resolution(2048)); }},
        {"shadow-buffer-4096", "shadow buffer scene, buffer 4096", [=] { return shipped("shadow-buffer.json", resolution(4096)); }},
    };
}

// Each class asked for (all, or --only's), timed: core on one thread and on two, llvmpipe
// on one and on its default threads; one JSON object, or a Markdown table.
int runSuite(const BenchOptions& o) {
    std::vector<SuiteScene> all = suiteScenes(), chosen;
    for (const std::string& name : o.only) {
        auto it = std::find_if(all.begin(), all.end(), [&](const SuiteScene& s) { return name == s.name; });
        if (it == all.end()) {
            std::string names;
            for (const SuiteScene& s : all) names += (names.empty() ? "" : ", ") + std::string(s.name);
            throw std::runtime_error("bench --only: no class \"" + name + "\" (there are: " + names + ")");
        }
        chosen.push_back(*it);
    }
    if (o.only.empty()) chosen = all;
    // Core on every class first, then llvmpipe on every class: Mesa's threads and the memory
    // it keeps after a scene then never share the machine with core's timing.
    struct Timed {
        Scene scene;
        double one = 0, two = 0;
        RunCounts counts;  // the work: polygons, scan lines and fragments of every pass
    };
    std::vector<Timed> timed;
    for (const SuiteScene& c : chosen) {
        std::fprintf(stderr, "bench --suite: core, %s\n", c.what);
        Timed t{c.make(), 0, 0, RunCounts{}};
        std::vector<Framebuffer> kept;  // (as llvmpipe keeps its buffer: reused and cleared each frame)
        t.one = medianSeconds(o.frames, [&] { render(t.scene, kept, 1); });
        t.two = medianSeconds(o.frames, [&] { render(t.scene, kept, 2); });
        t.counts = countRun(t.scene);
        timed.push_back(std::move(t));
    }
    Json rows = Json::array();
    for (std::size_t i = 0; i < chosen.size(); ++i) {
        const SuiteScene& c = chosen[i];
        const Scene& scene = timed[i].scene;
        double one = timed[i].one, two = timed[i].two;
        std::fprintf(stderr, "bench --suite: llvmpipe, %s\n", c.what);
        double glOne = glrefSeconds(scene, o.frames, "1");
        double glDefault = glrefDefaultSeconds(scene, o.frames);
        rows.push_back(Json{{"class", c.name},
                            {"what", c.what},
                            {"size", Json::array({scene.width, scene.height})},
                            {"work", Json{{"polygons", timed[i].counts.polygons},
                                          {"scanlines", timed[i].counts.scanlines},
                                          {"fragments", timed[i].counts.fills.pixelRecords}}},
                            {"medianMilliseconds", Json{{"core1", one * 1e3}, {"core2", two * 1e3},
                                                        {"llvmpipe1", glOne * 1e3}, {"llvmpipeDefault", glDefault * 1e3}}},
                            // Speed-ups: above 1, the first is the faster.
                            {"ratios", Json{{"core1OverLlvmpipe1", glOne / one}, {"core2OverLlvmpipe1", glOne / two},
                                            {"core2OverLlvmpipeDefault", glDefault / two}, {"core2OverCore1", one / two}}}});
    }
    if (!o.markdown) {
        Json j{{"frames", o.frames}, {"hardwareThreads", std::thread::hardware_concurrency()}, {"suite", rows}};
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    std::printf("| scene | core 1T | core 2T | llvmpipe 1T | llvmpipe default | core 1T / llvmpipe 1T | core 2T / 1T |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (const Json& r : rows) {
        const Json &ms = r["medianMilliseconds"], &q = r["ratios"];
        std::printf("| %s | %.2f ms | %.2f ms | %.2f ms | %.2f ms | %.2f | %.2f |\n", r["what"].get<std::string>().c_str(),
                    ms["core1"].get<double>(), ms["core2"].get<double>(), ms["llvmpipe1"].get<double>(),
                    ms["llvmpipeDefault"].get<double>(), q["core1OverLlvmpipe1"].get<double>(), q["core2OverCore1"].get<double>());
    }
    return 0;
}

}  // namespace

Action addBenchVerb(CLI::App& app) {
    auto options = std::make_shared<BenchOptions>();
    CLI::App* verb = app.add_subcommand("bench", "Time core's fast path, the recorder and llvmpipe on one scene (JSON)");
    addSceneOptions(verb, options->scene);
    verb->add_option("--frames", options->frames, "Frames timed per renderer (median reported)")->check(CLI::Range(1, 10000));
    verb->add_option("--budget", options->budgetMB, "Memory the recorder may take, in MB (default 2048)")
        ->check(CLI::Range(1, 1 << 20));
    verb->get_option("scene")->required(false);
    verb->add_flag("--suite", options->suite, "Every class of scene (docs/performance.md) instead of one: core on 1 and 2 "
                   "threads, llvmpipe on 1 and its default, one table");
    verb->add_option("--only", options->only, "With --suite: only these classes (teapot, slivers, small-triangles, "
                     "full-screen-quad, textured-cube, textured-cube-modulate, topic3, sphere-128, shadow-buffer-2048, "
                     "shadow-buffer-4096)");
    verb->add_flag("--markdown", options->markdown, "With --suite: a Markdown table instead of JSON");
    return [options]() {
        if (options->suite) {
            if (!options->scene.scene.empty()) throw std::runtime_error("bench: give a scene file or --suite, not both");
            return runSuite(*options);
        }
        if (!options->only.empty() || options->markdown) throw std::runtime_error("bench: --only and --markdown go with --suite");
        if (options->scene.scene.empty()) throw std::runtime_error("bench: give a scene file (or --suite)");
        Scene scene = loadWithOptions(options->scene);
        double megapixels = double(scene.width) * scene.height / 1e6;
        std::size_t pixelRecords = 0, checkpoints = 0;

        std::vector<Framebuffer> kept;  // (as llvmpipe keeps its buffer: reused and cleared each frame)
        double fast = medianSeconds(options->frames, [&] { render(scene, kept, 1); });
        int threads = int(std::min(8u, std::max(1u, std::thread::hardware_concurrency())));
        double fastThreads = medianSeconds(options->frames, [&] { render(scene, kept, threads); });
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
        std::size_t polygons = timeline.polygons().size(), scanlines = timeline.scanlines().size();
        double glOne = glrefSeconds(scene, options->frames, "1");
        double glDefault = glrefDefaultSeconds(scene, options->frames);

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
                                 {"polygons", polygons},
                                 {"scanlines", scanlines},
                                 {"bytesPerPixelRecord", sizeof(PixelRecord)},
                                 {"checkpoints", checkpoints}}}};
        std::cout << j.dump(2) << "\n";
        return 0;
    };
}

}  // namespace rs::cli
