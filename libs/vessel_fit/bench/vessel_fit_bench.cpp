// Wall time of a whole fit: the 120 s excitation trial (2401 samples, 15 windows of 8 s),
// started 30 % off, on the true state and on the sensor model; and one evaluation of the
// simulation error (what the optimiser pays per point).
#include <benchmark/benchmark.h>

#include "../../vessel/test/test_support.hpp"
#include "helmsman/vessel_fit/excitation.hpp"
#include "helmsman/vessel_fit/fit.hpp"

namespace hf = helmsman::vessel_fit;
namespace hv = helmsman::vessel;

namespace {

hv::VesselParams thirty_percent_off(hv::VesselParams p) {
  auto& d = p.hull.damping;
  d.d11_ns_per_m *= 1.3, d.d22_ns_per_m *= 0.7, d.d66_nms *= 1.3, d.n_rr_nms2 *= 0.7;
  p.azimuths[0].thrust_coefficient_ns2 *= 1.3, p.azimuths[1].thrust_coefficient_ns2 *= 0.7;
  p.bow_thruster.thrust_per_pwm_n *= 0.7;
  return p;
}

hf::ManoeuvreRecord trial(bool measured) {
  hf::ExcitationSettings s;
  s.measured_state = measured;
  const hv::VesselParams truth = hv::test::tito_neri();
  return hf::record_from_run(hf::excitation_run(truth, s), truth);
}

void BM_FitThirtyPercentOff(benchmark::State& state) {
  const hf::ManoeuvreRecord record = trial(state.range(0) != 0);
  const hv::VesselParams start = thirty_percent_off(hv::test::tito_neri());
  int evaluations = 0;
  for (auto _ : state) {
    const hf::FitResult r = hf::fit_vessel(record, start);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r.errors.cost);
  }
  state.counters["evaluations"] = evaluations;
}
BENCHMARK(BM_FitThirtyPercentOff)
    ->ArgName("measured")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Repetitions(5)
    ->Unit(benchmark::kMillisecond);

void BM_SimulationError(benchmark::State& state) {
  const hf::ManoeuvreRecord record = trial(false);
  const hv::VesselParams start = thirty_percent_off(hv::test::tito_neri());
  for (auto _ : state) benchmark::DoNotOptimize(hf::simulation_errors(record, start).cost);
}
BENCHMARK(BM_SimulationError)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
