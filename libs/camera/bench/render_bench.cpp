// Rendering throughput of the synthetic D435i on one core: 848x480 colour + depth.
#include <benchmark/benchmark.h>

#include "helmsman/camera/demo_scenes.hpp"
#include "helmsman/camera/rgbd_renderer.hpp"

namespace {

using helmsman::camera::Frame;
using helmsman::camera::RgbdRenderer;
using helmsman::camera::RgbdRendererParams;

void run(benchmark::State& state, const helmsman::camera::Scene& scene, bool mask) {
  RgbdRendererParams params;
  params.body_mask = mask;
  RgbdRenderer renderer(params, 7);
  Frame frame;
  std::int64_t stamp_ns = 0;
  for (auto _ : state) {
    renderer.render(scene, stamp_ns, frame);
    benchmark::DoNotOptimize(frame.depth_mm.data());
    stamp_ns += 33'333'333;
  }
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_FiveVessels(benchmark::State& state) {
  run(state, helmsman::camera::five_vessel_scene(), false);
}
void BM_FiveVesselsWithMask(benchmark::State& state) {
  run(state, helmsman::camera::five_vessel_scene(), true);
}
void BM_Harbour(benchmark::State& state) { run(state, helmsman::camera::harbour_scene(), true); }
void BM_EmptyWater(benchmark::State& state) { run(state, {}, false); }

}  // namespace

BENCHMARK(BM_FiveVessels)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FiveVesselsWithMask)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Harbour)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmptyWater)->Unit(benchmark::kMillisecond);
