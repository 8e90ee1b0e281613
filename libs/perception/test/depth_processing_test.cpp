#include "helmsman/perception/depth_processing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "helmsman/perception/water_plane.hpp"
#include "test_scenes.hpp"

namespace helmsman::perception {
namespace {

DepthImage flat_image(int w, int h, float depth_m) {
  DepthImage img;
  img.intrinsics.width_px = w;
  img.intrinsics.height_px = h;
  img.depth_m.assign(std::size_t(w * h), depth_m);
  return img;
}

TEST(Decimation, TakesTheMedianOfValidPixelsAndScalesIntrinsics) {
  camera::PinholeIntrinsics k;
  k.width_px = 4;
  k.height_px = 2;
  k.fx_px = k.fy_px = 100;
  k.cx_px = 2;
  k.cy_px = 1;
  // Left block: 1000, 0 (hole), 1100, 5000 -> median of {1000, 1100, 5000} = 1100 mm.
  // Right block: all holes -> 0.
  const std::vector<std::uint16_t> mm = {1000, 0, 0, 0, 1100, 5000, 0, 0};
  DepthImage out;
  decimate(mm, 0.001, k, {2, 0.28, 10.0}, out);
  ASSERT_EQ(out.width(), 2);
  ASSERT_EQ(out.height(), 1);
  EXPECT_NEAR(out.depth_m[0], 1.1f, 1e-6);
  EXPECT_EQ(out.depth_m[1], 0.0f);
  EXPECT_DOUBLE_EQ(out.intrinsics.fx_px, 50.0);
  EXPECT_DOUBLE_EQ(out.intrinsics.cx_px, 1.0);
  EXPECT_EQ(out.scale, 2);
}

TEST(Decimation, DropsDepthOutsideTheRange) {
  camera::PinholeIntrinsics k;
  k.width_px = 2;
  k.height_px = 1;
  DepthImage out;
  decimate({100, 12000}, 0.001, k, {1, 0.28, 10.0}, out);
  EXPECT_EQ(out.depth_m[0], 0.0f);
  EXPECT_EQ(out.depth_m[1], 0.0f);
}

TEST(HoleFill, FillsBoundedHolesWithTheFartherNeighbour) {
  DepthImage img = flat_image(10, 1, 0.0f);
  img.depth_m = {2.0f, 0.0f, 0.0f, 5.0f, 5.0f, 5.0f, 5.0f, 5.0f, 5.0f, 5.0f};
  fill_holes({true, 4}, img);
  EXPECT_EQ(img.depth_m[1], 5.0f);
  EXPECT_EQ(img.depth_m[2], 5.0f);
}

TEST(HoleFill, LeavesLongAndOpenRunsEmpty) {
  DepthImage img = flat_image(10, 1, 0.0f);
  img.depth_m = {2.0f, 0, 0, 0, 0, 0, 0, 3.0f, 0, 0};
  fill_holes({true, 4}, img);
  for (int i : {1, 6, 8, 9}) EXPECT_EQ(img.depth_m[std::size_t(i)], 0.0f) << i;
}

TEST(HoleFill, FillsDropoutsInARenderedFrame) {
  const camera::Frame f = test::render_scene(test::one_body(camera::BodyClass::kTugboat, 3, 0, 1));
  DepthImage img;
  decimate(f.depth_mm, f.depth_scale_m, f.intrinsics, {1, 0.28, 10.0}, img);
  const auto holes = [&] { return std::count(img.depth_m.begin(), img.depth_m.end(), 0.0f); };
  const auto before = holes();
  fill_holes({true, 4}, img);
  EXPECT_LT(holes(), before);
}

TEST(SpatialFilter, ReducesNoiseOnAPlaneAndKeepsAnEdge) {
  DepthImage img = flat_image(60, 40, 0.0f);
  std::mt19937 rng(4);
  std::normal_distribution<float> noise(0.0f, 0.015f);  // the camera model at 2 m
  for (int v = 0; v < 40; ++v) {
    for (int u = 0; u < 60; ++u) img.depth_m[img.index(u, v)] = (u < 30 ? 2.0f : 6.0f) + noise(rng);
  }
  const DepthImage raw = img;
  spatial_filter({}, img);
  double raw_err = 0, err = 0;
  for (int v = 0; v < 40; ++v) {
    for (int u = 5; u < 25; ++u) {
      raw_err += std::pow(raw.depth_m[raw.index(u, v)] - 2.0, 2);
      err += std::pow(img.depth_m[img.index(u, v)] - 2.0, 2);
    }
  }
  EXPECT_LT(err, 0.5 * raw_err);
  // Across the 4 m edge nothing is blended.
  for (int v = 0; v < 40; ++v) {
    EXPECT_LT(img.depth_m[img.index(29, v)], 2.5f);
    EXPECT_GT(img.depth_m[img.index(30, v)], 5.5f);
  }
}

TEST(TemporalFilter, SmoothsSmallChangesAndFollowsLargeOnes) {
  TemporalDepthFilter filter({true, 0.5, 0.05, 0.0});
  DepthImage a = flat_image(2, 1, 2.0f);
  filter.apply(a);
  DepthImage b = flat_image(2, 1, 2.02f);
  b.depth_m[1] = 4.0f;
  filter.apply(b);
  EXPECT_NEAR(b.depth_m[0], 2.01f, 1e-5);
  EXPECT_EQ(b.depth_m[1], 4.0f);
}

TEST(WaterPlane, RefinementFindsAWrongCameraHeight) {
  const camera::Frame f = test::render_scene({});
  DepthImage img;
  decimate(f.depth_mm, f.depth_scale_m, f.intrinsics, {2, 0.28, 10.0}, img);
  WaterPlane prior = water_plane_from_pose(f.camera_pose);
  EXPECT_NEAR(prior.camera_height_m, 0.2, 1e-9);
  prior.camera_height_m += 0.025;  // as if the ship heaved
  const WaterPlaneFit fit = refine_water_plane(img, prior, {});
  ASSERT_TRUE(fit.refined);
  EXPECT_NEAR(fit.plane.camera_height_m, 0.2, 0.004);
  EXPECT_GT(fit.plane.up_optical.dot(water_plane_from_pose(f.camera_pose).up_optical), 0.9999);
}

TEST(WaterPlane, NanDepthKeepsThePrior) {
  DepthImage img = flat_image(100, 100, std::numeric_limits<float>::quiet_NaN());
  img.intrinsics.cx_px = img.intrinsics.cy_px = 50;
  const WaterPlane prior;
  const WaterPlaneFit fit = refine_water_plane(img, prior, {});
  EXPECT_FALSE(fit.refined);
  EXPECT_EQ(fit.plane.camera_height_m, prior.camera_height_m);
}

}  // namespace
}  // namespace helmsman::perception
