// Benchmarks (Google Benchmark; not tests, never timed in ctest):
//   rasterstep_bench --benchmark_filter=Jump    jumping to any step of a 640 x 480 recording
//   rasterstep_bench --benchmark_filter=Render  the fast path and the recorder
// Scenes are the example scenes; the recording is the teapot at 640 x 480.
#include <benchmark/benchmark.h>

#include <random>

#include "core/io/scene_json.h"
#include "core/pipeline/pipeline.h"

namespace rs {
namespace {

Scene teapot(int width, int height) {
    Scene scene = loadScene(std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/teapot.json");
    resize(scene, width, height);
    return scene;
}

// Rebuild the framebuffer at a random step (the worst case: from the nearest checkpoint).
void JumpToAnyStep(benchmark::State& state) {
    static Timeline t = record(teapot(640, 480));
    std::mt19937 random(1);
    std::uniform_int_distribution<std::int64_t> anyStep(0, t.stepCount() - 1);
    for (auto _ : state) {
        Framebuffer fb = t.frameAt(anyStep(random));
        benchmark::DoNotOptimize(fb.color.rgb.data());
    }
    state.counters["steps"] = double(t.stepCount());
    state.counters["checkpoints"] = double(t.checkpointCount());
}
BENCHMARK(JumpToAnyStep)->Unit(benchmark::kMillisecond);

// One step back or forward from where the viewer is (an undo or a redo).
void StepOnePixel(benchmark::State& state) {
    static Timeline t = record(teapot(640, 480));
    std::int64_t at = t.stepCount() / 2;
    Framebuffer fb = t.frameAt(at);
    for (auto _ : state) {
        std::int64_t to = at + ((at & 1) ? -1 : 1);
        t.moveFrame(fb, at, to);
        at = to;
    }
}
BENCHMARK(StepOnePixel);

void RenderFastPath(benchmark::State& state) {
    Scene scene = teapot(int(state.range(0)), int(state.range(0)));
    std::vector<Framebuffer> kept;  // (reused from frame to frame, as a viewer playing keeps it)
    for (auto _ : state) benchmark::DoNotOptimize(render(scene, kept, 1).rgb.data());
}
BENCHMARK(RenderFastPath)->Arg(640)->Arg(1024)->Unit(benchmark::kMillisecond);

void RenderRecorded(benchmark::State& state) {
    Scene scene = teapot(int(state.range(0)), int(state.range(0)));
    Timeline t;
    for (auto _ : state) record(scene, t);
}
BENCHMARK(RenderRecorded)->Arg(640)->Arg(1024)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rs

BENCHMARK_MAIN();
