// The bridge's scene tick (scene_rate_hz, 5 Hz by default): the foxglove.SceneUpdate built
// and CDR-encoded, the LocationFix, and the dashboard's /state JSON, from a picture at the
// message bounds (64 obstacles of 64 vertices with margin rings, a 2048-point plan, a
// 2000-point track, 120 s of plot rows at 5 Hz, 12 services). Counters: p50 and p99 of one
// tick [us], and the bytes of the scene and of the JSON.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "dashboard.hpp"
#include "foxglove_cdr.hpp"
#include "helmsman/support/statistics.hpp"
#include "scene.hpp"

namespace hb = helmsman::bridge_service;

namespace {

constexpr std::int64_t kS = 1'000'000'000;

hb::LivePicture full_picture(int obstacle_count, int vertices, int plan_points) {
  hb::LivePicture p(2000, 0.1);
  for (int i = 0; i < 4000; ++i) {
    const double a = 0.002 * i;
    p.set_own_ship({i * kS / 5, {40 * std::cos(a), 40 * std::sin(a), a}, 0.5, 0.01, 0.001});
    if (i % 2 == 0) p.sample_plots(i * kS / 5);
  }
  std::vector<hb::ObstacleShape> obstacles;
  for (int k = 0; k < obstacle_count; ++k) {
    hb::ObstacleShape o{"track_" + std::to_string(k), "tugboat", {}};
    for (int v = 0; v < vertices; ++v) {
      const double a = 2 * M_PI * v / vertices;
      o.outline.push_back({5.0 * k + std::cos(a), 3.0 + 2 * std::sin(a)});
    }
    obstacles.push_back(std::move(o));
  }
  p.set_obstacles(std::move(obstacles));
  p.set_mission({{30, 30}, 2.0, 0.5});
  hb::Plan plan{1, "receding", {}};
  for (int i = 0; i < plan_points; ++i) plan.points.push_back({i * kS / 10, {0.05 * i, 0.02 * i}});
  p.set_plan(std::move(plan));
  p.set_control({"tracking", "mpc", 0.1, 0.01, 0.0});
  for (int s = 0; s < 12; ++s) {
    p.set_service({"service_" + std::to_string(s), "active", "host", 100 + s, 10.0, 0, 0, 0});
  }
  return p;
}

void BM_SceneTick(benchmark::State& state) {
  hb::LivePicture picture =
      full_picture(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                   static_cast<int>(state.range(2)));
  const helmsman::vessel_io::LocalFrame frame(helmsman::vessel_io::Datum{});
  std::vector<double> us;
  std::size_t scene_bytes = 0, json_bytes = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    picture.sample_plots(800 * kS);
    const auto scene = hb::encode(hb::build_scene(picture, hb::HullSize{}, 800 * kS));
    const auto fix = hb::encode(*hb::location_fix(picture, frame, 0.0));
    const std::string json = hb::dashboard_state(picture, 800 * kS, 0);
    us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    scene_bytes = scene.size();
    json_bytes = json.size();
    benchmark::DoNotOptimize(fix.data());
  }
  state.counters["p50_us"] = helmsman::support::quantile(us, 0.5);
  state.counters["p99_us"] = helmsman::support::quantile(us, 0.99);
  state.counters["scene_bytes"] = static_cast<double>(scene_bytes);
  state.counters["state_json_bytes"] = static_cast<double>(json_bytes);
}
BENCHMARK(BM_SceneTick)
    ->Args({64, 64, 2048})
    ->Args({3, 4, 31})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
