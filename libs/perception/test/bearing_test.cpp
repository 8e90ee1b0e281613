#include "helmsman/perception/bearing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "helmsman/perception/bev.hpp"

namespace helmsman::perception {
namespace {

constexpr double kPi = std::numbers::pi;

// A vessel's top view as points: a filled hull rectangle at deck height and, forward of
// midships, a taller superstructure block.
std::vector<CloudPoint> synthetic_vessel(const VesselClassInfo& v, Eigen::Vector2d centre,
                                         double psi) {
  std::vector<CloudPoint> pts;
  const double c = std::cos(psi), s = std::sin(psi);
  for (double x = -v.length_m / 2; x <= v.length_m / 2; x += 0.02) {
    for (double y = -v.beam_m / 2; y <= v.beam_m / 2; y += 0.02) {
      const double sup_x = v.superstructure_centre_of_length * v.length_m;
      const bool on_sup =
          std::abs(x - sup_x) < 0.5 * v.superstructure_length_of_length * v.length_m;
      const double h = on_sup ? 2 * v.freeboard_m : v.freeboard_m;
      const Eigen::Vector2d p = centre + Eigen::Vector2d(c * x - s * y, s * x + c * y);
      pts.push_back({{p.x(), p.y(), -h}, h});
    }
  }
  return pts;
}

TEST(PcaBearing, RecoversAxisBowAndSizeOfAFullFootprint) {
  const ClassTable t;
  for (double psi : {-2.5, -0.4, 0.9, 2.2}) {
    const auto pts = synthetic_vessel(t.offshore_vessel, {3.0, 1.0}, psi);
    BearingInput in{pts, {0, 0}, VesselClass::kOffshoreVessel, &t.offshore_vessel};
    const BearingEstimate e = PcaBearingEstimator{}.estimate(in);
    ASSERT_TRUE(e.valid);
    EXPECT_LT(std::abs(wrap_angle(e.heading_rad - psi)), 0.05) << psi;
    EXPECT_NEAR(e.length_m, t.offshore_vessel.length_m, 0.05);
    EXPECT_NEAR(e.beam_m, t.offshore_vessel.beam_m, 0.05);
    EXPECT_LT((e.centre_ne_m - Eigen::Vector2d(3.0, 1.0)).norm(), 0.03);
  }
}

TEST(ProfileFitBearing, UnknownClassFallsBackToPca) {
  const ClassTable t;
  const auto pts = synthetic_vessel(t.tugboat, {2.0, 0.0}, 0.3);
  BearingInput in{pts, {0, 0}, VesselClass::kUnknown, nullptr};
  const BearingEstimate e = ProfileFitBearingEstimator{}.estimate(in);
  ASSERT_TRUE(e.valid);
  EXPECT_LT(std::abs(wrap_angle(e.heading_rad - 0.3)), 0.05);
}

TEST(Bev, HeightIsColourCodedAndAxesAreNorthUpEastRight) {
  std::vector<CloudPoint> pts = {{{1.0, 0.0, -0.1}, 0.1}, {{0.0, 1.0, -0.4}, 0.4}};
  BevImage img;
  make_bev_image(pts, {0.0, 0.0}, {100, 0.05, 0.5}, img);
  const auto cell = [&](const Eigen::Vector2d& ne) {
    const Eigen::Vector2d px = img.pixel_of(ne);
    return &img.rgb[std::size_t(3 * (int(px.y()) * img.size_px + int(px.x())))];
  };
  const Eigen::Vector2d north_px = img.pixel_of({1.0, 0.0});
  EXPECT_LT(north_px.y(), 50);                          // north is up
  EXPECT_GT(img.pixel_of({0.0, 1.0}).x(), 50);          // east is right
  EXPECT_GT(cell({0.0, 1.0})[0], cell({1.0, 0.0})[0]);  // higher point, brighter red
  EXPECT_LT((img.ne_of(north_px) - Eigen::Vector2d(1.0, 0.0)).norm(), 1e-9);
}

TEST(Bev, YawConventionsRoundTrip) {
  EXPECT_NEAR(ned_heading_from_bev_yaw(0.0), kPi / 2, 1e-12);  // BEV x = east
  EXPECT_NEAR(ned_heading_from_bev_yaw(kPi / 2), 0.0, 1e-12);  // BEV y = north
  for (double h : {-3.0, -1.0, 0.0, 2.0, 3.1}) {
    EXPECT_NEAR(wrap_angle(ned_heading_from_bev_yaw(bev_yaw_from_ned_heading(h)) - h), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace helmsman::perception
