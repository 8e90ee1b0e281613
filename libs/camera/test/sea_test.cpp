#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "helmsman/camera/demo_scenes.hpp"
#include "helmsman/camera/rgbd_renderer.hpp"

namespace helmsman::camera {
namespace {

constexpr std::int64_t kStamp = 1'234'567'890;

TEST(HardWorld, SameSeedAndStampGiveTheIdenticalFrameWhateverCameBefore) {
  RgbdRenderer a(hard_world_params(), 3), b(hard_world_params(), 3);
  const Scene scene = harbour_scene();
  (void)b.render(five_vessel_scene(), 99);  // history must not matter
  const Frame fa = a.render(scene, kStamp), fb = b.render(scene, kStamp);
  EXPECT_EQ(fa.rgb, fb.rgb);
  EXPECT_EQ(fa.depth_mm, fb.depth_mm);
  EXPECT_EQ(fa.body_mask, fb.body_mask);
  const Frame later = a.render(scene, kStamp + 33'333'333);
  EXPECT_NE(later.depth_mm, fa.depth_mm);  // the sea moves
}

TEST(HardWorld, FrameCarriesTheThreeDofPoseWhileTheCameraHeavesAndRolls) {
  const RgbdRendererParams p = hard_world_params();
  const OwnShipPose own{1.0, -2.0, 0.7};
  const CameraPose nominal = camera_pose(p.mount, own);
  double max_tilt = 0.0, max_heave = 0.0;
  for (int k = 0; k < 40; ++k) {
    const double t = 0.1 * k;
    const CameraPose seen = sea_camera_pose(p.sea, nominal, own, t);
    const Eigen::Vector3d down_nominal = nominal.world_from_optical.col(1);
    const Eigen::Vector3d down_seen = seen.world_from_optical.col(1);
    max_tilt = std::max(max_tilt, std::acos(std::min(1.0, down_nominal.dot(down_seen))));
    max_heave = std::max(max_heave, std::abs(seen.position_ned_m.z() - nominal.position_ned_m.z()));
  }
  EXPECT_GT(max_tilt, 0.01);    // rad: the rolling camera the perception must cope with
  EXPECT_LT(max_tilt, 0.12);    // but a ship's, not a buoy's
  EXPECT_GT(max_heave, 0.004);  // m
  RgbdRenderer renderer(p, 1);
  Scene scene;
  scene.own_ship = own;
  const Frame f = renderer.render(scene, kStamp);
  EXPECT_TRUE(f.camera_pose.position_ned_m.isApprox(nominal.position_ned_m));
  EXPECT_TRUE(f.camera_pose.world_from_optical.isApprox(nominal.world_from_optical));
}

TEST(HardWorld, WaterDepthIsNotTheFlatPlanesAndReachesFifteenMetres) {
  RgbdRendererParams p = hard_world_params();
  p.depth.sigma_per_range2 = 0;
  p.depth.dropout_near = p.depth.dropout_at_max_range = 0;
  p.sea.glint_depth_dropout = 0;
  p.sea.reflection_depth_probability = 0;
  RgbdRenderer renderer(p, 1);
  const Frame f = renderer.render(Scene{}, kStamp);
  RgbdRendererParams flat_params = p;
  flat_params.sea.enabled = false;
  const Frame flat = RgbdRenderer(flat_params, 1).render(Scene{}, kStamp);
  int differ = 0, far = 0, valid = 0;
  for (std::size_t i = 0; i < f.depth_mm.size(); ++i) {
    if (f.depth_mm[i] == 0 || flat.depth_mm[i] == 0) continue;
    ++valid;
    differ += std::abs(int(f.depth_mm[i]) - int(flat.depth_mm[i])) > 20;
    far += f.depth_mm[i] > 12'000;
  }
  EXPECT_GT(differ, valid / 4);
  EXPECT_GT(far, 0);
}

TEST(HardWorld, HullsAreMirroredInTheWaterBelowThem) {
  RgbdRendererParams p = hard_world_params();
  p.colour.sigma_levels = 0;
  p.sea.exposure_amplitude = 0;
  Scene scene;
  Body red = default_body(1, BodyClass::kStaticBox, 3.0, 0.0, 1.57);
  red.dimensions = {1.0, 0.4, 0.3};
  red.colour = Rgb8{250, 10, 10};
  scene.bodies = {red};
  RgbdRenderer renderer(p, 1);
  const Frame with = renderer.render(scene, kStamp);
  const Frame without = renderer.render(Scene{}, kStamp);
  // Below the box's waterline in its columns: water, but redder than without the box
  // (red against blue: the mirrored sky is brighter than a shaded hull).
  int redder = 0, water = 0;
  for (int v = 250; v < 300; ++v) {
    for (int u = 400; u < 450; ++u) {
      const std::size_t i = with.index(u, v);
      if (with.body_mask[i] != kNoBody) continue;
      ++water;
      const auto redness = [&](const Frame& f) { return int(f.rgb[3 * i]) - f.rgb[3 * i + 2]; };
      redder += redness(with) > redness(without) + 20;
    }
  }
  ASSERT_GT(water, 100);
  EXPECT_GT(redder, water / 4);
}

TEST(HardWorld, RejectsBadSeaParameters) {
  RgbdRendererParams p = hard_world_params();
  p.sea.waves[0].wavelength_m = 0.0;
  EXPECT_THROW(RgbdRenderer(p, 1), std::invalid_argument);
  p = hard_world_params();
  p.sea.exposure_period_s = 0.0;
  EXPECT_THROW(RgbdRenderer(p, 1), std::invalid_argument);
  p = hard_world_params();
  p.sea.glint_depth_dropout = 1.5;
  EXPECT_THROW(RgbdRenderer(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace helmsman::camera
