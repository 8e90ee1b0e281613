#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "helmsman/vessel/environment.hpp"
#include "helmsman/vessel/sensors.hpp"
#include "helmsman/vessel/simulator.hpp"
#include "test_support.hpp"

namespace hv = helmsman::vessel;
namespace sc = helmsman::scenario;

TEST(Environment, OffByDefault) {
  hv::EnvironmentModel env({}, 1);
  for (int i = 0; i < 100; ++i) env.step(0.005);
  EXPECT_EQ(env.tau_env(0.7), hv::Vector3::Zero());
}

TEST(Environment, WindIsFixedInNedAndRotatesIntoBody) {
  sc::Environment e;
  e.wind_force_n = 0.2;
  e.wind_direction_rad = M_PI / 2;  // pushes east
  hv::EnvironmentModel env(e, 1);
  const hv::Vector3 heading_north = env.tau_env(0.0);
  EXPECT_NEAR(heading_north(1), 0.2, 1e-12);  // east = starboard when heading north
  const hv::Vector3 heading_east = env.tau_env(M_PI / 2);
  EXPECT_NEAR(heading_east(0), 0.2, 1e-12);  // from astern when heading east
}

TEST(Environment, WavesHaveTheConfiguredSpreadAndAreSeeded) {
  sc::Environment e;
  e.wave_force_amplitude_n = 0.1;
  e.wave_moment_amplitude_nm = 0.02;
  e.wave_time_constant_s = 1.0;
  hv::EnvironmentModel a(e, 42), b(e, 42), c(e, 43);
  double sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    a.step(0.01);
    b.step(0.01);
    c.step(0.01);
    sum2 += a.wave_state()(0) * a.wave_state()(0);
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.1, 0.01);
  EXPECT_EQ(a.wave_state(), b.wave_state());
  EXPECT_NE(a.wave_state(), c.wave_state());
}

TEST(Sensors, RateLatencyAndValidity) {
  hv::SensorParams p;
  p.gnss.rate_hz = 5.0;
  p.gnss.latency_s = 0.1;
  p.gnss.stale_after_s = 0.5;
  p.heading.rate_hz = 20.0;
  hv::SensorModel s(p, 1);
  hv::VesselState truth{1.0, 2.0, 0.5, 0, 0, 0};
  std::int64_t t = 0;
  for (; t < 50'000'000; t += 5'000'000) s.step(t, truth);
  EXPECT_FALSE(s.measured().position_valid);  // first fix (t = 0) not yet released
  for (; t <= 1'000'000'000; t += 5'000'000) s.step(t, truth);
  // Fixes at 0, 0.2, ..., 0.8 s released; the one at 1.0 s is still in flight.
  EXPECT_EQ(s.measured().position_seq, 5u);
  EXPECT_EQ(s.measured().position_stamp_ns, 800'000'000);
  EXPECT_TRUE(s.measured().position_valid);
  EXPECT_DOUBLE_EQ(s.measured().x_m, 1.0);  // no noise configured
  EXPECT_EQ(s.measured().heading_seq, 21u);
}

TEST(Sensors, DropoutsMakeDataStale) {
  hv::SensorParams p;
  p.gnss.dropout_probability = 1.0;
  p.gnss.stale_after_s = 0.5;
  hv::SensorModel s(p, 1);
  for (std::int64_t t = 0; t <= 2'000'000'000; t += 10'000'000) s.step(t, {});
  EXPECT_FALSE(s.measured().position_valid);
  EXPECT_EQ(s.measured().position_seq, 0u);
  EXPECT_EQ(s.measured().position_dropouts, 11u);  // 5 Hz over 2 s, including t = 0
  EXPECT_TRUE(s.measured().heading_valid);
}

TEST(Sensors, NoiseHasTheConfiguredSpread) {
  hv::SensorParams p;
  p.heading.rate_hz = 100.0;
  p.heading.heading_noise_rad = 0.02;
  hv::SensorModel s(p, 9);
  double sum = 0, sum2 = 0;
  int n = 0;
  std::uint64_t seen = 0;
  for (std::int64_t t = 0; t < 100'000'000'000; t += 10'000'000) {
    const auto& m = s.step(t, {0, 0, 1.0, 0, 0, 0});
    if (m.heading_seq == seen) continue;
    seen = m.heading_seq;
    sum += m.psi_rad - 1.0;
    sum2 += (m.psi_rad - 1.0) * (m.psi_rad - 1.0);
    ++n;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.002);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.002);
}

TEST(Simulator, EnvironmentMovesAShipWithoutThrust) {
  sc::Environment e;
  e.wind_force_n = 0.3;
  e.wind_direction_rad = 0.0;
  hv::VesselSimulator sim(hv::test::tito_neri(), e, {}, 2);
  sim.advance_to(30'000'000'000);
  EXPECT_GT(sim.truth().x_m, 1.0);  // blown north
  EXPECT_TRUE(hv::is_finite(sim.truth()));
}

TEST(Environment, CurrentIsConstantUnlessVariationIsSet) {
  sc::Environment e;
  e.current_north_mps = 0.1;
  hv::EnvironmentModel still(e, 1);
  for (int i = 0; i < 1000; ++i) still.step(0.01);
  EXPECT_DOUBLE_EQ(still.current().north_mps, 0.1);
  e.current_variation_mps = 0.02;
  e.current_time_constant_s = 5.0;
  hv::EnvironmentModel varying(e, 1);
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < 20000; ++i) {
    varying.step(0.01);
    lo = std::min(lo, varying.current().north_mps);
    hi = std::max(hi, varying.current().north_mps);
  }
  EXPECT_GT(hi - lo, 0.02);  // it moves
  EXPECT_LT(hi - lo, 0.2);   // but stays within a few sigma of the mean
}
