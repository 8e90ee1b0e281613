// The PCL stages and the shape classifier on frames of the synthetic camera's hard world.

#include <gtest/gtest.h>

#include <cmath>

#include "helmsman/camera/rgbd_renderer.hpp"
#include "helmsman/perception/cloud_stages.hpp"
#include "helmsman/perception/pipeline.hpp"

namespace helmsman::perception {
namespace {

namespace cam = helmsman::camera;

PerceptionParams hard_params() {
  PerceptionParams p;
  p.depth.decimation.max_depth_m = 16.0;
  return p;
}

// A stamp at which the sea has tilted the camera well beyond the RANSAC's accuracy.
TEST(WaterPlaneRansac, FollowsTheCameraTheSeaTiltsAndHeaves) {
  const cam::RgbdRendererParams rp = cam::hard_world_params();
  cam::RgbdRenderer renderer(rp, 5);
  const cam::OwnShipPose own{0.0, 0.0, 0.3};
  const cam::CameraPose nominal = cam::camera_pose(rp.mount, own);
  std::int64_t stamp = 0;
  cam::CameraPose truth = nominal;
  for (int k = 0; k < 200; ++k) {  // the first stamp with a tilt over 0.02 rad
    stamp = std::int64_t(k) * 50'000'000;
    truth = cam::sea_camera_pose(rp.sea, nominal, own, double(stamp) * 1e-9);
    if (water_plane_from_pose(truth).up_optical.dot(water_plane_from_pose(nominal).up_optical) <
        std::cos(0.02))
      break;
  }
  const WaterPlane prior = water_plane_from_pose(nominal), exact = water_plane_from_pose(truth);
  ASSERT_LT(prior.up_optical.dot(exact.up_optical), std::cos(0.02));
  cam::Scene scene;
  scene.own_ship = own;
  const cam::Frame frame = renderer.render(scene, stamp);
  PerceptionPipeline pipeline(hard_params());
  pipeline.process_depth(frame);
  const WaterPlaneFit& fit = pipeline.fit_water(frame);
  ASSERT_TRUE(fit.refined);
  EXPECT_GT(fit.plane.up_optical.dot(exact.up_optical), std::cos(0.008));
  EXPECT_NEAR(fit.plane.camera_height_m, exact.camera_height_m, 0.01);
}

TEST(WaterPlaneRansac, KeepsThePriorWithoutWater) {
  DepthImage empty;
  empty.depth_m.assign(std::size_t(empty.intrinsics.pixel_count()), 0.0f);
  const WaterPlane prior;
  const WaterPlaneFit fit = fit_water_plane_ransac(empty, prior, {});
  EXPECT_FALSE(fit.refined);
  EXPECT_EQ(fit.plane.up_optical, prior.up_optical);
}

cam::Body bait(std::uint32_t id, double x, double y, double psi, cam::BodyDimensions d,
               cam::Rgb8 colour) {
  cam::Body b = cam::default_body(id, cam::BodyClass::kStaticBox, x, y, psi);
  b.dimensions = d;
  b.colour = colour;
  return b;
}

struct Reports {
  int tug = 0, tug_right = 0, osv = 0, bait = 0, obstacles = 0;
};

// Six frames (six sea states) of the scene; vessel reports sorted by where they are.
Reports observe_scene(const cam::Scene& scene, const cam::Body& tug, const cam::Body& osv) {
  cam::RgbdRenderer renderer(cam::hard_world_params(), 11);
  PerceptionPipeline pipeline(hard_params());
  Reports r;
  for (int k = 0; k < 6; ++k) {
    const cam::Frame frame = renderer.render(scene, std::int64_t(k) * 333'333'333);
    for (const ObjectEstimate& e : pipeline.observe(frame)) {
      if (e.vessel_class == VesselClass::kUnknown) {
        ++r.obstacles;
        continue;
      }
      const Eigen::Vector2d p = e.position_ne_m;
      const bool at_tug = (p - Eigen::Vector2d(tug.x_m, tug.y_m)).norm() < 0.4;
      const bool at_osv = (p - Eigen::Vector2d(osv.x_m, osv.y_m)).norm() < 0.5;
      r.tug += at_tug;
      r.tug_right += at_tug && e.vessel_class == VesselClass::kTugboat;
      r.osv += at_osv;
      r.bait += !at_tug && !at_osv;
    }
  }
  return r;
}

struct Vessels {
  cam::Body tug, osv;
};

Vessels vessels_in_swapped_paint() {
  cam::Body tug = cam::default_body(1, cam::BodyClass::kTugboat, 4.0, -2.4, 0.8);
  tug.colour = cam::Rgb8{30, 60, 140};  // the offshore vessel's paint on a tug
  cam::Body osv = cam::default_body(2, cam::BodyClass::kOffshoreVessel, 6.0, 3.6, -1.2);
  osv.colour = cam::Rgb8{200, 40, 35};  // and the tug's on an offshore vessel
  return {tug, osv};
}

// Buoys and debris are obstacles, never vessels; vessels in each other's paint are vessels.
TEST(ShapeClassifier, BuoysAndDebrisAreNotVesselsButVesselsInAnyPaintAre) {
  const Vessels v = vessels_in_swapped_paint();
  cam::Scene scene;
  scene.bodies = {bait(101, 3.0, -0.9, 0.0, {0.10, 0.10, 0.22}, {240, 180, 20}),   // buoy
                  bait(102, 5.0, 1.5, 0.4, {0.08, 0.08, 0.18}, {230, 60, 20}),     // buoy
                  bait(103, 2.5, 0.5, 1.0, {0.40, 0.12, 0.025}, {90, 70, 50}),     // debris
                  bait(104, 7.0, -0.5, 2.0, {0.30, 0.18, 0.03}, {200, 200, 190}),  // debris
                  v.tug,
                  v.osv};
  const Reports r = observe_scene(scene, v.tug, v.osv);
  EXPECT_EQ(r.bait, 0);
  EXPECT_GE(r.tug, 5);
  EXPECT_GE(r.tug_right, 5);
  EXPECT_GE(r.osv, 5);        // (its class is right in 2 of 6: class accuracy is the eval's figure)
  EXPECT_GE(r.obstacles, 6);  // the buoys are seen, as obstacles
}

// A quay wall across the far side: its bulk is an obstacle. (Known weakness, README: a
// short end piece of it can still pass for a tug.)
TEST(ShapeClassifier, AQuayWallIsMostlyAnObstacle) {
  const Vessels v = vessels_in_swapped_paint();
  cam::Scene scene;
  scene.bodies = {bait(104, 12.0, 0.0, 1.5708, {8.0, 0.6, 0.3}, {128, 124, 118}), v.tug, v.osv};
  const Reports r = observe_scene(scene, v.tug, v.osv);
  EXPECT_GE(r.obstacles, 6);  // the wall, every frame
  EXPECT_LE(r.bait, 6);       // at most one wall piece per frame taken for a vessel
  EXPECT_GE(r.tug, 5);
  EXPECT_GE(r.osv, 5);
}

TEST(CloudFilter, StatisticalOutlierRemovalDropsStrayPoints) {
  std::vector<CloudPoint> cloud;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 10; ++j) cloud.push_back({{5.0 + 0.02 * i, 0.02 * j, -0.05}, 0.05});
  }
  cloud.push_back({{6.5, 0.8, -0.05}, 0.05});  // a stray stereo match
  CloudFilterParams p;
  filter_object_cloud(cloud, Eigen::Vector3d::Zero(), p);
  EXPECT_EQ(cloud.size(), 200u);
  for (const CloudPoint& q : cloud) EXPECT_LT(q.ned_m.x(), 6.0);
}

}  // namespace
}  // namespace helmsman::perception
