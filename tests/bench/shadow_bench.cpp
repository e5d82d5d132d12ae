// Shadows, speed against accuracy (Google Benchmark; not a test):
//   rasterstep_bench --benchmark_filter=Shadow
// The fast path's time per frame at 320 x 240 (the shadow buffer loaded every frame), and
// as counters the share of visible pixels whose verdict differs from rays cast towards the
// light (core/measure/shadow_reference.h), with acne and misses apart.
#include <benchmark/benchmark.h>

#include "core/io/scene_json.h"
#include "core/pipeline/pipeline.h"
#include "core/measure/shadow_reference.h"

namespace rs {
namespace {

const std::string kScenes = std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/";

void count(benchmark::State& state, const Scene& scene) {
    ShadowErrors e = shadowErrors(scene);
    state.counters["wrong_percent"] = 100.0 * e.wrongShare();
    state.counters["acne"] = double(e.acne);
    state.counters["missed"] = double(e.missed);
    state.counters["visible"] = double(e.visible);
}

// Args: the resolution, and the bias: 0 none at all, 1 the scene's (0.0005, slope 2), 2 a
// large one (0.05, slope 2).
void ShadowBuffer(benchmark::State& state) {
    Scene scene = loadScene(kScenes + "shadow-buffer.json");
    resize(scene, 320, 240);
    scene.shadows.resolution = int(state.range(0));
    if (state.range(1) == 0) scene.shadows.bias = 0, scene.shadows.slopeBias = 0;
    if (state.range(1) == 2) scene.shadows.bias = 0.05f;
    for (auto _ : state) {
        Image image = render(scene);
        benchmark::DoNotOptimize(image.rgb.data());
    }
    count(state, scene);
}
BENCHMARK(ShadowBuffer)
    ->ArgsProduct({{64, 256, 1024, 2048, 4096}, {0, 1, 2}})
    ->ArgNames({"resolution", "bias"})
    ->Unit(benchmark::kMillisecond);

// Projected shadows on the notes' box (the only kind of scene they can draw), and the shadow
// buffer on the same scene for comparison.
void ProjectedShadows(benchmark::State& state) {
    Scene scene = loadScene(kScenes + "shadow-box.json");
    resize(scene, 320, 240);
    if (state.range(0) > 0) {
        scene.shadows.method = ShadowMethod::buffer;
        scene.shadows.resolution = int(state.range(0));
        scene.shadows.nearDist = 1;
        scene.shadows.farDist = 20;
        scene.shadows.slopeBias = 2;
    }
    for (auto _ : state) {
        Image image = render(scene);
        benchmark::DoNotOptimize(image.rgb.data());
    }
    count(state, scene);
}
BENCHMARK(ProjectedShadows)->Arg(0)->Arg(1024)->Arg(2048)->ArgName("buffer")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rs
