// Texture-coordinate stepping, speed against accuracy (Google Benchmark; not a test):
//   rasterstep_bench --benchmark_filter=Stepping
// The face of core/measure/stepping_error.h turned 0 to 85 degrees, 512 x 512 pixels, a
// 256 x 256 texture; each method's fast-path time per frame, and as counters its error
// in texels against exact ray-plane intersections (rmse, max) and the pixels covered.
#include <benchmark/benchmark.h>

#include "core/pipeline/pipeline.h"
#include "core/measure/stepping_error.h"

namespace rs {
namespace {

const TextureStepping kMethods[] = {TextureStepping::affine, TextureStepping::corrected, TextureStepping::hyperbolic};

// Args: the angle in degrees, the method (0 affine, 1 corrected every 16, 2 hyperbolic).
void Stepping(benchmark::State& state) {
    Scene scene = tiltedFace(double(state.range(0)), 512, 256, kMethods[state.range(1)], 16);
    for (auto _ : state) {
        Image image = render(scene);
        benchmark::DoNotOptimize(image.rgb.data());
    }
    SteppingError e = steppingError(scene);
    state.counters["rmse_texels"] = e.rmse;
    state.counters["max_texels"] = e.max;
    state.counters["pixels"] = double(e.pixels);
}
BENCHMARK(Stepping)
    ->ArgsProduct({{0, 30, 45, 60, 75, 85}, {0, 1, 2}})
    ->ArgNames({"degrees", "method"})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rs
