#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "helmsman/vessel/actuators.hpp"
#include "helmsman/vessel/simulator.hpp"
#include "test_support.hpp"

namespace hv = helmsman::vessel;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDt = 0.005;

hv::ThrusterCommand command(double n, double angle, double pwm) {
  return {{{n, angle}, {n, angle}}, pwm};
}

}  // namespace

TEST(Actuators, RatesAndLimitsAreRespected) {
  hv::VesselParams p = hv::test::tito_neri();
  hv::ThrusterSet t(p);
  t.command(command(60.0, 2.356, 1.0));
  double last_n = 0, last_a = 0, last_pwm = 0;
  for (int i = 0; i < 400; ++i) {  // 2 s
    t.step(kDt);
    const auto& a = t.azimuths()[0];
    EXPECT_LE(a.speed_rps() - last_n, 120.0 * kDt + 1e-12);
    EXPECT_LE(a.angle_rad() - last_a, 0.7 * M_PI * kDt + 1e-9);
    EXPECT_LE(t.bow().pwm() - last_pwm, 2.0 * kDt + 1e-12);
    last_n = a.speed_rps();
    last_a = a.angle_rad();
    last_pwm = t.bow().pwm();
  }
  EXPECT_NEAR(last_n, 60.0, 1e-9);    // reached after 0.5 s at 120 rev/s^2
  EXPECT_NEAR(last_pwm, 1.0, 1e-12);  // reached after 0.5 s at 2 /s
  EXPECT_LE(last_a, 3 * M_PI / 4);
  EXPECT_NEAR(last_a, 2.356, 1e-9);  // 0.94 s at 0.7*pi rad/s
}

TEST(Actuators, OutOfRangeCommandsAreClampedAndCounted) {
  hv::VesselParams p = hv::test::tito_neri();
  hv::ThrusterSet t(p);
  t.command(command(100.0, -4.0, 2.0));  // 2 azimuths x 2 fields + bow = 5 clamps
  EXPECT_EQ(t.diagnostics().out_of_range_clamped, 5u);
  EXPECT_DOUBLE_EQ(t.setpoint().azimuths[1].speed_rps, 60.0);
  EXPECT_NEAR(t.setpoint().azimuths[1].angle_rad, -3 * M_PI / 4, 1e-6);
  EXPECT_DOUBLE_EQ(t.setpoint().bow_pwm, 1.0);
  for (int i = 0; i < 1000; ++i) t.step(kDt);
  EXPECT_LE(std::abs(t.azimuths()[0].speed_rps()), 60.0);
  EXPECT_GE(t.azimuths()[0].angle_rad(), p.azimuths[0].min_angle_rad);
}

TEST(Actuators, NonFiniteCommandKeepsPreviousSetpointAndIsCounted) {
  hv::VesselParams p = hv::test::tito_neri();
  hv::ThrusterSet t(p);
  t.command(command(20.0, 0.1, 0.2));
  t.command(command(kNaN, kInf, -kInf));
  EXPECT_EQ(t.diagnostics().non_finite_rejected, 5u);
  EXPECT_DOUBLE_EQ(t.setpoint().azimuths[0].speed_rps, 20.0);
  EXPECT_DOUBLE_EQ(t.setpoint().azimuths[0].angle_rad, 0.1);
  EXPECT_DOUBLE_EQ(t.setpoint().bow_pwm, 0.2);
}

TEST(Actuators, WrongAzimuthCountIsRejected) {
  hv::ThrusterSet t(hv::test::tito_neri());
  t.command({{{10.0, 0.0}}, 0.0});
  EXPECT_EQ(t.diagnostics().wrong_size_rejected, 1u);
  EXPECT_DOUBLE_EQ(t.setpoint().azimuths[0].speed_rps, 0.0);
}

TEST(Actuators, ThrustCurvesAndMoments) {
  hv::VesselParams p = hv::test::tito_neri();
  hv::AzimuthThruster a(p.azimuths[0]);  // starboard, (-0.405, +0.075)
  for (int i = 0; i < 200; ++i) a.step({-30.0, M_PI / 2}, kDt);
  EXPECT_NEAR(a.thrust_n(), -0.0009752 * 900.0, 1e-12);  // reverse thrust, n*|n|
  const hv::Vector3 tau = a.tau();  // thrust along -y at the stern: bow swings to starboard
  EXPECT_NEAR(tau(0), 0.0, 1e-9);
  EXPECT_NEAR(tau(1), 0.0009752 * -900.0, 1e-9);
  EXPECT_NEAR(tau(2), -0.405 * tau(1), 1e-9);
  hv::TunnelThruster b(p.bow_thruster);
  for (int i = 0; i < 200; ++i) b.step(0.5, kDt);
  EXPECT_NEAR(b.tau()(1), 3.575 * 0.5, 1e-12);
  EXPECT_NEAR(b.tau()(2), 0.311 * 3.575 * 0.5, 1e-12);
}

TEST(Actuators, ModelNeverProducesNaNUnderGarbageCommands) {
  hv::VesselSimulator sim(hv::test::tito_neri(), {}, {}, 3);
  const double garbage[] = {kNaN, kInf, -kInf, 1e300, -1e300, 0.0, 40.0};
  std::int64_t t = 0;
  for (int i = 0; i < 200; ++i) {
    const double g = garbage[i % 7], h = garbage[(i * 3 + 1) % 7];
    sim.command(command(g, h, g));
    t += 50'000'000;
    sim.advance_to(t);
    ASSERT_TRUE(hv::is_finite(sim.truth())) << "at command " << i;
  }
  EXPECT_GT(sim.command_diagnostics().non_finite_rejected, 100u);
  EXPECT_GT(sim.command_diagnostics().out_of_range_clamped, 50u);
  EXPECT_EQ(sim.integration_faults(), 0u);
}
