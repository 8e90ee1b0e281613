#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "helmsman/vessel/fossen_model.hpp"
#include "helmsman/vessel/manoeuvres.hpp"
#include "helmsman/vessel/nomoto.hpp"
#include "test_support.hpp"

namespace hv = helmsman::vessel;

TEST(NomotoFit, RecoversKnownParametersFromNoisyData) {
  const double k = 2.0, tc = 1.5, delta = 0.5;
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<double> t, y;
  for (int i = 0; i < 200; ++i) {
    const double ti = 0.05 * i;
    t.push_back(ti);
    y.push_back(0.3 + k * delta * (ti - tc * (1 - std::exp(-ti / tc))) + noise(rng));
  }
  const hv::NomotoFitResult f = hv::fit_nomoto(t, y, delta);
  ASSERT_TRUE(f.converged);
  EXPECT_NEAR(f.k_per_s, k, 0.02);
  EXPECT_NEAR(f.t_s, tc, 0.05);
  EXPECT_NEAR(f.psi0_rad, 0.3, 0.01);
  EXPECT_NEAR(f.rms_error_rad, 0.01, 0.002);
}

TEST(NomotoFit, DegenerateInputIsNotConverged) {
  EXPECT_FALSE(hv::fit_nomoto({0, 1}, {0, 1}, 0.5).converged);
  EXPECT_FALSE(hv::fit_nomoto({0, 1, 2, 3, 4, 5}, {0, 1, 2, 3, 4, 5}, 0.0).converged);
}

TEST(Identification, TitoNeriGivesFinitePositiveReproducibleModel) {
  hv::VesselParams p = hv::test::tito_neri();
  hv::IdentificationSettings s;
  s.repetitions = 3;  // keeps the test fast; the tool uses 10
  const hv::IdentificationResult a = hv::identify_nomoto(p, s);
  const hv::IdentificationResult b = hv::identify_nomoto(p, s);
  ASSERT_TRUE(a.fit.converged);
  EXPECT_TRUE(std::isfinite(a.fit.k_per_s));
  EXPECT_GT(a.fit.k_per_s, 0.0);
  EXPECT_GT(a.fit.t_s, 0.0);
  EXPECT_LT(a.fit.rms_error_rad, 0.1);
  EXPECT_GT(a.surge_speed_mps, 0.2);
  EXPECT_DOUBLE_EQ(a.fit.k_per_s, b.fit.k_per_s);
  EXPECT_DOUBLE_EQ(a.fit.t_s, b.fit.t_s);
  EXPECT_GT(a.t_s.size(), 100u);  // 16 Hz over 10 s
}

TEST(Identification, NoiseFreeFitIsCloseToNoisyFit) {
  hv::VesselParams p = hv::test::tito_neri();
  hv::IdentificationSettings s;
  s.repetitions = 3;
  const auto noisy = hv::identify_nomoto(p, s);
  s.sensor_noise = false;
  s.repetitions = 1;
  const auto clean = hv::identify_nomoto(p, s);
  EXPECT_NEAR(noisy.fit.k_per_s, clean.fit.k_per_s, 0.05 * clean.fit.k_per_s);
  EXPECT_NEAR(noisy.fit.t_s, clean.fit.t_s, 0.1 * clean.fit.t_s);
}

TEST(Manoeuvres, TurningCircleFiguresArePlausible) {
  const auto r = hv::turning_circle(hv::test::tito_neri(), {});
  ASSERT_TRUE(r.completed);
  EXPECT_GT(r.advance_m, 0.0);
  EXPECT_GT(r.transfer_m, 0.0);  // turns to starboard
  EXPECT_GT(r.tactical_diameter_m, r.transfer_m);
  EXPECT_GT(r.steady_diameter_m, 0.0);
  EXPECT_LT(r.tactical_diameter_m, 20.0);               // a tug: a few ship lengths
  EXPECT_LT(r.steady_speed_mps, r.approach_speed_mps);  // speed loss in the turn
  EXPECT_GT(r.time_to_180_s, r.time_to_90_s);
}

TEST(Manoeuvres, ZigZagFiguresArePlausible) {
  const auto z = hv::zigzag(hv::test::tito_neri(), {});
  ASSERT_TRUE(z.completed);
  EXPECT_GT(z.first_overshoot_rad, 0.0);
  EXPECT_GT(z.second_overshoot_rad, 0.0);
  EXPECT_LT(z.first_overshoot_rad, M_PI);
  EXPECT_GT(z.time_to_first_switch_s, 0.0);
  EXPECT_EQ(z.switches, 3);
}

TEST(Manoeuvres, PrimarySourceSwayAddedMassIsDirectionallyUnstableButBounded) {
  const hv::VesselParams ras =
      hv::load_vessel_params(hv::test::repo_file("config/vessels/tito_neri_ras.yaml"));
  EXPECT_GT(hv::FossenModel(ras.hull).sway_yaw_growth_rate(0.3), 0.1);
  EXPECT_LT(hv::FossenModel(hv::test::tito_neri().hull).sway_yaw_growth_rate(0.3), 0.0);
  const auto z = hv::zigzag(ras, {});
  EXPECT_FALSE(z.completed);  // 10 degrees of steering cannot stop the swing
  EXPECT_EQ(z.switches, 1);
}
