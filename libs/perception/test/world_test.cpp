#include "helmsman/perception/world.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "helmsman/camera/rgbd_renderer.hpp"
#include "helmsman/perception/types.hpp"

namespace helmsman::perception {
namespace {

TEST(World, CameraPoseMatchesTheSimulatorsMount) {
  for (double psi : {-2.0, 0.0, 0.7}) {
    for (double pitch : {-0.3, 0.0, 0.2}) {
      const OwnShipState own{3.0, -1.0, psi};
      const CameraExtrinsics mount{{0.3, 0.1, -0.25}, 0.2, pitch};
      camera::CameraMount cm;
      cm.x_m = 0.3;
      cm.y_m = 0.1;
      cm.z_m = -0.25;
      cm.yaw_rad = 0.2;
      cm.pitch_rad = pitch;
      const camera::CameraPose expected = camera::camera_pose(cm, {3.0, -1.0, psi});
      const camera::CameraPose got = camera_pose_in_ned(own, mount);
      EXPECT_LT((got.position_ned_m - expected.position_ned_m).norm(), 1e-12);
      EXPECT_LT((got.world_from_optical - expected.world_from_optical).norm(), 1e-12);
    }
  }
}

TEST(World, BodyOffsetsRotateWithTheHeading) {
  const Eigen::Vector2d p = ned_from_body({1.0, 2.0, std::numbers::pi / 2}, {1.0, 0.0});
  EXPECT_NEAR(p.x(), 1.0, 1e-12);  // heading east: forward is +east
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
}

TEST(Angles, WrapIntoMinusPiPi) {
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2 * std::numbers::pi, 1e-12);
  EXPECT_LE(std::abs(wrap_angle(std::numbers::pi)), std::numbers::pi);
}

TEST(ImageBoxes, IntersectionOverUnion) {
  EXPECT_DOUBLE_EQ(intersection_over_union({0, 0, 10, 10}, {0, 0, 10, 10}), 1.0);
  EXPECT_DOUBLE_EQ(intersection_over_union({0, 0, 10, 10}, {5, 0, 15, 10}), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(intersection_over_union({0, 0, 10, 10}, {20, 20, 30, 30}), 0.0);
}

}  // namespace
}  // namespace helmsman::perception
