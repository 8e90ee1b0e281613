// The fit recovers the vessel's own parameters from an excitation trial flown in lockstep,
// started 30 % off in alternating directions.
#include "helmsman/vessel_fit/fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "../../vessel/test/test_support.hpp"
#include "helmsman/vessel_fit/excitation.hpp"

// A fit is seconds in a release build and many minutes in the Debug sanitizer build; its
// memory paths are those of VesselFitRecord and simtool.fit_json, which do run there.
#ifdef __SANITIZE_ADDRESS__
#define SKIP_UNDER_SANITIZERS() GTEST_SKIP() << "minutes per fit under the sanitizers"
#else
#define SKIP_UNDER_SANITIZERS() static_cast<void>(0)
#endif

namespace hf = helmsman::vessel_fit;
namespace hv = helmsman::vessel;

namespace {

// The true values by fit key.
std::map<std::string, double> truth_values(const hv::VesselParams& p) {
  std::map<std::string, double> v = {{"d11_ns_per_m", p.hull.damping.d11_ns_per_m},
                                     {"d22_ns_per_m", p.hull.damping.d22_ns_per_m},
                                     {"d66_nms", p.hull.damping.d66_nms},
                                     {"n_rr_nms2", p.hull.damping.n_rr_nms2},
                                     {"thrust_per_pwm_n", p.bow_thruster.thrust_per_pwm_n}};
  for (const auto& a : p.azimuths) v[a.id + ".thrust_coefficient_ns2"] = a.thrust_coefficient_ns2;
  return v;
}

// Every fitted value 30 % off the truth, up and down in turn (first = 1.3: d11 up).
hv::VesselParams perturbed(hv::VesselParams p, double first = 1.3) {
  const double second = 2.0 - first;
  auto& d = p.hull.damping;
  d.d11_ns_per_m *= first, d.d22_ns_per_m *= second, d.d66_nms *= first, d.n_rr_nms2 *= second;
  double f = first;
  for (auto& a : p.azimuths) a.thrust_coefficient_ns2 *= f, f = 2.0 - f;
  p.bow_thruster.thrust_per_pwm_n *= second;
  return p;
}

hf::ManoeuvreRecord trial(bool measured_state, std::uint64_t seed = 1) {
  const hv::VesselParams truth = hv::test::tito_neri();
  hf::ExcitationSettings s;
  s.measured_state = measured_state;
  s.seed = seed;
  return hf::record_from_run(hf::excitation_run(truth, s), truth);
}

void print(const hf::FitResult& r) {
  std::cerr << r.evaluations << " evaluations, " << r.stop_reason << ", rms position "
            << r.errors.rms_position_m << " m, heading " << r.errors.rms_heading_rad << " rad\n";
  for (const auto& v : r.values)
    std::cerr << "  " << v.key << " " << v.start << " -> " << v.fitted << "\n";
}

void expect_recovered(const hf::FitResult& r, double tolerance) {
  const auto truth = truth_values(hv::test::tito_neri());
  ASSERT_EQ(r.values.size(), truth.size());
  for (const auto& v : r.values) {
    const double t = truth.at(v.key);
    EXPECT_GT(std::abs(v.start - t), 0.29 * t) << v.key << " did not start 30 % off";
    EXPECT_NEAR(v.fitted, t, tolerance * t) << v.key << " from " << v.start;
  }
  EXPECT_TRUE(r.held.empty());
  EXPECT_LT(r.errors.cost, r.start_errors.cost);
}

}  // namespace

TEST(VesselFit, RecoversThirtyPercentOffWithinFivePercentOnTheTrueState) {
  SKIP_UNDER_SANITIZERS();
  const hv::VesselParams truth = hv::test::tito_neri();
  const hf::FitResult r = hf::fit_vessel(trial(false), perturbed(truth));
  print(r);
  expect_recovered(r, 0.05);
  EXPECT_TRUE(r.converged) << r.stop_reason;
  EXPECT_LT(r.errors.rms_position_m, 0.005);
  EXPECT_LT(r.errors.rms_heading_rad, 0.002);
  EXPECT_GT(r.start_errors.rms_position_m, 0.2);
}

// The sensor model of the vessel file: GNSS at 5 Hz with 2 cm noise and 0.1 s latency,
// heading at 16 Hz with 0.01 rad noise, held between fixes at the 20 Hz trace rate.
TEST(VesselFit, RecoversThirtyPercentOffWithinTenPercentWithTheSensorModel) {
  SKIP_UNDER_SANITIZERS();
  const hv::VesselParams truth = hv::test::tito_neri();
  const hf::FitResult r = hf::fit_vessel(trial(true), perturbed(truth));
  print(r);
  expect_recovered(r, 0.10);
  EXPECT_TRUE(r.converged) << r.stop_reason;
  EXPECT_LT(r.errors.rms_position_m, 0.15);
}

TEST(VesselFit, RecoversFromTheOtherSideWithAnotherNoiseSeed) {
  SKIP_UNDER_SANITIZERS();
  const hv::VesselParams truth = hv::test::tito_neri();
  const hf::FitResult r = hf::fit_vessel(trial(true, 4), perturbed(truth, 0.7));
  print(r);
  expect_recovered(r, 0.10);
}

// A run that logs only the pose, at 10 Hz (a boat whose log has no velocities): every
// window starts from velocities differenced from the poses.
TEST(VesselFit, FitsATraceWithoutVelocitiesAtTenHertz) {
  SKIP_UNDER_SANITIZERS();
  const hv::VesselParams truth = hv::test::tito_neri();
  auto run = hf::excitation_run(truth, {});
  std::vector<helmsman::runfolder::TraceSample> poses;
  for (std::size_t i = 0; i < run.trace.size(); i += 2) {
    poses.push_back(run.trace[i]);
    poses.back().u_mps = poses.back().v_mps = poses.back().r_radps = std::nullopt;
  }
  run.trace = poses;
  const hf::FitResult r = hf::fit_vessel(hf::record_from_run(run, truth), perturbed(truth));
  print(r);
  expect_recovered(r, 0.05);
  EXPECT_EQ(r.errors.rms_speed_mps, 0.0);  // nothing to compare with
}

// One window over the whole run (single shooting): the simulation of a model 30 % off
// drifts away within seconds and the optimiser is lost; the windows are what converges.
TEST(VesselFit, OneLongWindowDoesNotRecoverTheParameters) {
  SKIP_UNDER_SANITIZERS();
  const hv::VesselParams truth = hv::test::tito_neri();
  hf::FitSettings s;
  s.window_s = 1000.0, s.refine_window_s = 0.0, s.max_evaluations = 400;
  const hf::FitResult r = hf::fit_vessel(trial(false), perturbed(truth), s);
  print(r);
  EXPECT_EQ(r.windows, 1u);
  const auto truth_by_key = truth_values(truth);
  double worst = 0.0;
  for (const auto& v : r.values) {
    worst = std::max(worst, std::abs(v.fitted / truth_by_key.at(v.key) - 1.0));
  }
  EXPECT_GT(worst, 0.10);
}
