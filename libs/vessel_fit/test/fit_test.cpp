// The fit recovers the vessel's own parameters from an excitation trial flown in lockstep,
// started 30 % off in alternating directions.
#include "helmsman/vessel_fit/fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "fit_support.hpp"
#include "helmsman/vessel_fit/excitation.hpp"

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

// Every fitted value 30 % off the truth, up and down in turn.
hv::VesselParams perturbed(hv::VesselParams p) {
  auto& d = p.hull.damping;
  d.d11_ns_per_m *= 1.3, d.d22_ns_per_m *= 0.7, d.d66_nms *= 1.3, d.n_rr_nms2 *= 0.7;
  double f = 1.3;
  for (auto& a : p.azimuths) a.thrust_coefficient_ns2 *= f, f = 2.0 - f;
  p.bow_thruster.thrust_per_pwm_n *= 0.7;
  return p;
}

hf::FitResult fit_trial(bool measured_state) {
  const hv::VesselParams truth = helmsman::vessel_fit::test::tito_neri();
  hf::ExcitationSettings s;
  s.measured_state = measured_state;
  const auto run = hf::excitation_run(truth, s);
  const hf::ManoeuvreRecord record = hf::record_from_run(run, truth);
  return hf::fit_vessel(record, perturbed(truth));
}

void expect_recovered(const hf::FitResult& r, double tolerance) {
  const auto truth = truth_values(helmsman::vessel_fit::test::tito_neri());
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
  const hf::FitResult r = fit_trial(false);
  expect_recovered(r, 0.05);
  EXPECT_TRUE(r.converged) << r.stop_reason;
  EXPECT_LT(r.errors.rms_position_m, 0.005);
  EXPECT_LT(r.errors.rms_heading_rad, 0.002);
  std::cerr << "evaluations " << r.evaluations << " stop " << r.stop_reason << "\n";
  for (const auto& v : r.values) std::cerr << v.key << " " << v.start << " -> " << v.fitted << "\n";
}

TEST(VesselFit, RecoversThirtyPercentOffWithinTenPercentWithTheSensorModel) {
  const hf::FitResult r = fit_trial(true);
  expect_recovered(r, 0.10);
  std::cerr << "evaluations " << r.evaluations << " stop " << r.stop_reason << " rms pos "
            << r.errors.rms_position_m << " psi " << r.errors.rms_heading_rad << "\n";
  for (const auto& v : r.values) std::cerr << v.key << " " << v.start << " -> " << v.fitted << "\n";
}
