#include "helmsman/vessel_io/local_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "helmsman/vessel_io/nav_estimator.hpp"

namespace helmsman::vessel_io {
namespace {

TEST(LocalFrame, DatumIsTheOriginAndAxesAreNorthEastDown) {
  LocalFrame f(Datum{52.0, 4.37, 0.0});
  const auto o = f.to_ned({52.0, 4.37, 0.0});
  EXPECT_NEAR(o.north_m, 0.0, 1e-9);
  EXPECT_NEAR(o.east_m, 0.0, 1e-9);
  // One arc-minute of latitude at 52 deg is about 1853 m; of longitude 1853 * cos(52) m.
  const auto n = f.to_ned({52.0 + 1.0 / 60.0, 4.37, 0.0});
  EXPECT_NEAR(n.north_m, 1854.0, 3.0);
  EXPECT_NEAR(n.east_m, 0.0, 0.01);
  const auto e = f.to_ned({52.0, 4.37 + 1.0 / 60.0, 0.0});
  EXPECT_NEAR(e.east_m, 1143.0, 3.0);
  EXPECT_GT(e.down_m, 0.0);  // the earth curves away below the tangent plane
}

TEST(LocalFrame, RoundTripIsBelowAMillimetre) {
  LocalFrame f(Datum{});
  for (const Ned p : {Ned{12.5, -3.25, 0.0}, Ned{-40.0, 25.0, 0.1}, Ned{0.7, 0.4, 0.0}}) {
    const auto back = f.to_ned(f.to_geodetic(p));
    EXPECT_NEAR(back.north_m, p.north_m, 1e-6);
    EXPECT_NEAR(back.east_m, p.east_m, 1e-6);
  }
  EXPECT_TRUE(valid_datum(Datum{}));
  EXPECT_FALSE(valid_datum(Datum{91.0, 0.0, 0.0}));
  EXPECT_FALSE(valid_datum(Datum{0.0, 200.0, 0.0}));
}

TEST(NavEstimator, VelocityFromFixesAndYawRateFromHeading) {
  NavEstimator e({});
  const std::int64_t dt = 200'000'000;  // 5 Hz
  for (int i = 0; i < 50; ++i) e.on_fix(i * dt, 0.3 * 0.2 * i, -0.1 * 0.2 * i);
  ASSERT_TRUE(e.has_velocity());
  EXPECT_NEAR(e.velocity_north_mps(), 0.3, 1e-6);
  EXPECT_NEAR(e.velocity_east_mps(), -0.1, 1e-6);
  const std::int64_t dh = 40'000'000;  // 25 Hz, turning at 0.2 rad/s through +-pi
  for (int i = 0; i < 200; ++i) e.on_heading(i * dh, wrap_pi(3.0 + 0.2 * 0.04 * i), std::nullopt);
  EXPECT_NEAR(e.r_radps(), 0.2, 1e-3);
  EXPECT_NEAR(e.psi_rad(), wrap_pi(3.0 + 0.2 * 0.04 * 199), 1e-3);
  e.on_heading(200 * dh, 0.0, 0.05);  // the gyro, when there is one, is taken as it is
  EXPECT_DOUBLE_EQ(e.r_radps(), 0.05);
  // A long gap restarts the filter instead of seeing a huge speed.
  e.on_fix(60 * dt + 5'000'000'000, 100.0, 100.0);
  EXPECT_FALSE(e.has_velocity());
  EXPECT_DOUBLE_EQ(e.north_m(), 100.0);
}

TEST(NavEstimator, MagnetometerHeadingWithOffset) {
  // Heading psi: m_x = B cos psi, m_y = -B sin psi.
  for (double psi : {0.0, 0.5, -2.0, 3.0}) {
    const auto h = magnetometer_heading(20.0 * std::cos(psi), -20.0 * std::sin(psi), 0.0);
    ASSERT_TRUE(h);
    EXPECT_NEAR(*h, psi, 1e-12);
  }
  EXPECT_NEAR(*magnetometer_heading(20.0, 0.0, 0.1), 0.1, 1e-12);
  EXPECT_FALSE(magnetometer_heading(0.0, 0.0, 0.0));
}

TEST(NavEstimator, ImuAxesToTheBodyFrame) {
  // The BNO055 flat, x forward (z up): y and z change sign; z down is the body frame.
  const std::array<double, 3> v{1.0, 2.0, 3.0};
  EXPECT_EQ(body_from_imu(v, ImuAxes::kZUp), (std::array<double, 3>{1.0, -2.0, -3.0}));
  EXPECT_EQ(body_from_imu(v, ImuAxes::kZDown), v);
  EXPECT_EQ(imu_from_body(body_from_imu(v, ImuAxes::kZUp), ImuAxes::kZUp), v);
  // Heading east (pi/2) seen by a z-up magnetometer: the field's horizontal part is on the
  // port side (+y), the vertical part on -z.
  const auto m = body_from_imu({0.0, 18.5, -45.5}, ImuAxes::kZUp);
  EXPECT_NEAR(*magnetometer_heading(m[0], m[1], 0.0), M_PI / 2.0, 1e-12);
  EXPECT_EQ(parse_imu_axes("z_up"), ImuAxes::kZUp);
  EXPECT_EQ(parse_imu_axes(to_string(ImuAxes::kZDown)), ImuAxes::kZDown);
  EXPECT_FALSE(parse_imu_axes("z_left"));
}

}  // namespace
}  // namespace helmsman::vessel_io
