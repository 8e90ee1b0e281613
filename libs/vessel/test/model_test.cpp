#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "helmsman/vessel/fossen_model.hpp"
#include "helmsman/vessel/simulator.hpp"
#include "test_support.hpp"

namespace hv = helmsman::vessel;

namespace {

hv::VesselState moving() { return {0.0, 0.0, 0.3, 0.5, 0.1, 0.4}; }

// Integrates a free (tau = 0) coast for duration_s at step dt_s.
hv::VesselState coast(const hv::FossenModel& m, hv::VesselState s, double dt_s, double duration_s) {
  const int n = static_cast<int>(std::lround(duration_s / dt_s));
  for (int i = 0; i < n; ++i) s = m.step(s, hv::Vector3::Zero(), {}, dt_s);
  return s;
}

}  // namespace

TEST(FossenModel, CoriolisIsSkewSymmetric) {
  hv::FossenModel m(hv::test::tito_neri().hull);
  const hv::Matrix3 c = m.coriolis({0.4, -0.2, 0.7});
  EXPECT_LT((c + c.transpose()).norm(), 1e-12);
  EXPECT_GT(c.norm(), 1.0);  // and not trivially zero
}

// Passivity: C is skew and D positive definite, so with tau = 0 the kinetic energy never
// grows. Single velocity components need not be monotone (sway-yaw damping and Coriolis
// couple them), except for pure surge, which is decoupled.
TEST(FossenModel, FreeDecayIsMonotone) {
  hv::FossenModel m(hv::test::tito_neri().hull);
  hv::VesselState s = moving();
  double energy = m.kinetic_energy_j({s.u_mps, s.v_mps, s.r_radps});
  double speed = std::abs(s.u_mps);
  for (int i = 0; i < 12000; ++i) {  // 60 s at 200 Hz
    s = m.step(s, hv::Vector3::Zero(), {}, 0.005);
    const double e = m.kinetic_energy_j({s.u_mps, s.v_mps, s.r_radps});
    ASSERT_LE(e, energy * (1.0 + 1e-12)) << "energy grew at step " << i;
    energy = e;
  }
  EXPECT_LT(energy, 1e-2 * m.kinetic_energy_j({0.5, 0.1, 0.4}));  // yaw: T ~ 22 s
  // The slowest mode is surge-free yaw; surge itself must have decayed away.
  EXPECT_LT(std::abs(s.u_mps), 0.02 * speed);
}

TEST(FossenModel, PureSurgeDecayIsMonotoneAndStaysStraight) {
  hv::FossenModel m(hv::test::tito_neri().hull);
  hv::VesselState s{0, 0, 0, 0.6, 0, 0};
  for (int i = 0; i < 4000; ++i) {
    const hv::VesselState n = m.step(s, hv::Vector3::Zero(), {}, 0.005);
    ASSERT_LT(n.u_mps, s.u_mps);
    ASSERT_GT(n.u_mps, 0.0);
    s = n;
  }
  EXPECT_EQ(s.v_mps, 0.0);
  EXPECT_EQ(s.r_radps, 0.0);
}

TEST(FossenModel, SurgeDecayMatchesAnalyticExponential) {
  hv::VesselParams p = hv::test::tito_neri();
  hv::FossenModel m(p.hull);
  const hv::VesselState s = coast(m, {0, 0, 0, 0.5, 0, 0}, 0.005, 5.0);
  const double tau_s =
      (p.hull.mass.m_kg + p.hull.added_mass.x_udot_kg) / p.hull.damping.d11_ns_per_m;
  EXPECT_NEAR(s.u_mps, 0.5 * std::exp(-5.0 / tau_s), 1e-9);
  EXPECT_NEAR(s.x_m, 0.5 * tau_s * (1.0 - std::exp(-5.0 / tau_s)), 1e-8);
}

TEST(FossenModel, Rk4ConvergesAtFourthOrder) {
  hv::FossenModel m(hv::test::tito_neri().hull);
  const hv::Vector3 tau(1.0, 0.3, 0.2);  // keeps r > 0: |r|*r is only C1 at r = 0
  auto run = [&](double dt) {
    hv::VesselState s = moving();
    const int n = static_cast<int>(std::lround(4.0 / dt));
    for (int i = 0; i < n; ++i) s = m.step(s, tau, {0.05, -0.02}, dt);
    return s;
  };
  const hv::VesselState ref = run(0.0005);
  auto err = [&](const hv::VesselState& s) {
    return std::max({std::abs(s.x_m - ref.x_m), std::abs(s.y_m - ref.y_m),
                     std::abs(s.psi_rad - ref.psi_rad), std::abs(s.u_mps - ref.u_mps),
                     std::abs(s.v_mps - ref.v_mps), std::abs(s.r_radps - ref.r_radps)});
  };
  // Over four halvings of the step a fourth-order method gains 16^4 = 65536; single
  // halvings are noisy because component errors change sign.
  const double gain = err(run(0.16)) / err(run(0.01));
  EXPECT_GT(gain, std::pow(2.0, 14));
  EXPECT_LT(gain, std::pow(2.0, 18));
  EXPECT_LT(err(run(0.005)), 1e-10);  // the default 200 Hz step is far below model error
}

TEST(FossenModel, SteadySurgeBalancesThrustAndDamping) {
  hv::VesselParams p = hv::test::tito_neri();
  hv::FossenModel m(p.hull);
  const hv::VesselState s = coast(m, {}, 0.005, 0.0);
  hv::VesselState x = s;
  for (int i = 0; i < 20000; ++i) x = m.step(x, {1.0, 0, 0}, {}, 0.005);
  EXPECT_NEAR(x.u_mps, 1.0 / p.hull.damping.d11_ns_per_m, 1e-6);
}

TEST(FossenModel, CurrentCarriesADriftingHull) {
  hv::FossenModel m(hv::test::tito_neri().hull);
  hv::VesselState s{0, 0, 1.0, 0, 0, 0};
  // Start at rest over ground: the water moves, so the hull accelerates to the current.
  for (int i = 0; i < 40000; ++i) s = m.step(s, hv::Vector3::Zero(), {0.1, 0.05}, 0.005);
  const double vn = std::cos(s.psi_rad) * s.u_mps - std::sin(s.psi_rad) * s.v_mps;
  const double ve = std::sin(s.psi_rad) * s.u_mps + std::cos(s.psi_rad) * s.v_mps;
  EXPECT_NEAR(vn, 0.1, 1e-4);
  EXPECT_NEAR(ve, 0.05, 1e-4);
}

TEST(FossenModel, WrapAngle) {
  EXPECT_NEAR(hv::wrap_angle(3.5 * M_PI), -0.5 * M_PI, 1e-12);
  EXPECT_NEAR(hv::wrap_angle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(hv::wrap_angle(0.25), 0.25, 1e-15);
}

TEST(VesselSimulator, AdvanceToUsesWholeInternalSteps) {
  hv::VesselParams p = hv::test::tito_neri();
  hv::VesselSimulator sim(p, {}, {}, 1);
  sim.advance_to(1'002'000'000);  // 1.002 s at 200 Hz: 200 steps, 2 ms left over
  EXPECT_EQ(sim.time_ns(), 1'000'000'000);
  sim.advance_to(500'000'000);  // never goes back
  EXPECT_EQ(sim.time_ns(), 1'000'000'000);
}
