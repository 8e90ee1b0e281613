#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>

#include "helmsman/camera/demo_scenes.hpp"
#include "helmsman/camera/rgbd_renderer.hpp"

namespace helmsman::camera {
namespace {

// Noise-free, texture-free camera: every pixel is exactly predictable.
RgbdRendererParams quiet_params() {
  RgbdRendererParams p;
  p.depth.sigma_per_range2 = 0;
  p.depth.dropout_near = 0;
  p.depth.dropout_at_max_range = 0;
  p.colour.sigma_levels = 0;
  p.appearance.water_texture_levels = 0;
  return p;
}

Body box_at(std::uint32_t id, double x, double y, double psi, BodyDimensions d) {
  Body b = default_body(id, BodyClass::kStaticBox, x, y, psi);
  b.dimensions = d;
  return b;
}

struct PixelBox {
  int u_min = 1 << 30, u_max = -1, v_min = 1 << 30, v_max = -1, count = 0;
};

PixelBox mask_box(const Frame& f, std::uint32_t id) {
  PixelBox box;
  for (int v = 0; v < f.height(); ++v) {
    for (int u = 0; u < f.width(); ++u) {
      if (f.body_mask[f.index(u, v)] != id) continue;
      box.u_min = std::min(box.u_min, u);
      box.u_max = std::max(box.u_max, u);
      box.v_min = std::min(box.v_min, v);
      box.v_max = std::max(box.v_max, v);
      ++box.count;
    }
  }
  return box;
}

// Camera optical centre for the default mount with the own ship at the origin, north.
double camera_x() { return RgbdRendererParams{}.mount.x_m; }

TEST(RgbdRenderer, BoxStraightAheadIsCentredAtItsFrontFaceDepth) {
  RgbdRenderer renderer(quiet_params(), 1);
  const double length = 0.6;
  Scene scene;
  scene.bodies = {box_at(7, camera_x() + 3.0, 0.0, 0.0, {length, 1.0, 0.6})};
  const Frame f = renderer.render(scene, 0);
  ASSERT_EQ(f.rgb.size(), 848u * 480u * 3u);
  const std::size_t centre = f.index(424, 240);
  EXPECT_EQ(f.body_mask[centre], 7u);
  EXPECT_NEAR(f.depth_mm[centre], 3000.0 - 1000.0 * length / 2, 1.0);
  const PixelBox box = mask_box(f, 7);
  EXPECT_NEAR((box.u_min + box.u_max + 1) / 2.0, 424.0, 1.0);
  // 1.0 m beam at 2.7 m: 612 * 1.0 / 2.7 = 227 px wide.
  EXPECT_NEAR(box.u_max - box.u_min + 1, 612.0 / 2.7, 2.0);
}

TEST(RgbdRenderer, BodyBehindTheCameraIsInvisible) {
  RgbdRenderer renderer(quiet_params(), 1);
  Scene empty;
  Scene behind;
  behind.bodies = {box_at(3, camera_x() - 3.0, 0.0, 0.0, {0.6, 1.0, 0.6}),
                   default_body(4, BodyClass::kTugboat, camera_x() - 0.8, 0.0, 0.0)};
  const Frame a = renderer.render(empty, 0);
  const Frame b = renderer.render(behind, 0);
  EXPECT_EQ(mask_box(b, 3).count, 0);
  EXPECT_EQ(mask_box(b, 4).count, 0);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.depth_mm, b.depth_mm);
}

TEST(RgbdRenderer, BodyStraddlingTheCameraIsClippedNotLost) {
  RgbdRenderer renderer(quiet_params(), 1);
  Scene scene;  // a long wall beside the camera, from behind it to 5 m ahead
  scene.bodies = {box_at(5, camera_x() + 1.0, 1.0, 0.0, {8.0, 0.2, 1.0})};
  const Frame f = renderer.render(scene, 0);
  const PixelBox box = mask_box(f, 5);
  EXPECT_GT(box.count, 10000);
  EXPECT_EQ(box.u_max, 847);  // it runs out of the right edge of the image
}

TEST(RgbdRenderer, BodyBeyondMaxRangeHasColourButNoDepth) {
  RgbdRenderer renderer(quiet_params(), 1);
  Scene scene;
  scene.bodies = {box_at(9, camera_x() + 15.0, 0.0, 0.0, {1.0, 3.0, 1.0})};
  const Frame f = renderer.render(scene, 0);
  const Frame empty = renderer.render(Scene{}, 0);
  int seen = 0, with_depth = 0, recoloured = 0;
  for (std::size_t p = 0; p < f.body_mask.size(); ++p) {
    if (f.body_mask[p] != 9) continue;
    ++seen;
    with_depth += f.depth_mm[p] != 0;
    int diff = 0;
    for (int c = 0; c < 3; ++c) diff += std::abs(f.rgb[3 * p + c] - empty.rgb[3 * p + c]);
    recoloured += diff > 20;
  }
  EXPECT_GT(seen, 1000);
  EXPECT_EQ(with_depth, 0);
  EXPECT_EQ(recoloured, seen);
}

// Row index where water starts: the first row whose pixel-centre ray points down.
int expected_first_water_row(const RgbdRendererParams& p) {
  const PinholeIntrinsics& k = p.intrinsics;
  return int(std::ceil(k.cy_px + k.fy_px * std::tan(p.mount.pitch_rad) - 0.5));
}

int row_sum(const Frame& f, int v) {
  int sum = 0;
  for (int u = 0; u < f.width(); ++u) {
    const std::size_t p = f.index(u, v);
    sum += f.rgb[3 * p] + f.rgb[3 * p + 1] + f.rgb[3 * p + 2];
  }
  return sum;
}

class HorizonTest : public ::testing::TestWithParam<double> {};

TEST_P(HorizonTest, HorizonRowFollowsCameraPitch) {
  RgbdRendererParams p = quiet_params();
  p.mount.pitch_rad = GetParam();
  RgbdRenderer renderer(p, 1);
  const Frame f = renderer.render(Scene{}, 0);
  int jump_row = 0, biggest = -1;
  for (int v = 1; v < f.height(); ++v) {
    const int jump = std::abs(row_sum(f, v) - row_sum(f, v - 1));
    if (jump > biggest) biggest = jump, jump_row = v;
  }
  const int horizon = expected_first_water_row(p);
  EXPECT_NEAR(jump_row, horizon, 1);
  EXPECT_NEAR(jump_row, 240 + 612 * std::tan(GetParam()), 1.5);
  // No depth in the sky, and the first measurable water row is where z = max range.
  for (int v = 0; v < horizon; ++v) EXPECT_EQ(f.depth_mm[f.index(424, v)], 0) << v;
  const double height = -p.mount.z_m, max_range = p.depth.max_range_m;
  const double theta = p.mount.pitch_rad;
  // Optical depth z of water on row v: h / (cos(theta) y_n - sin(theta)).
  const double y_n = (height / max_range + std::sin(theta)) / std::cos(theta);
  const int first_measured = int(std::ceil(240 + 612 * y_n - 0.5));
  EXPECT_EQ(f.depth_mm[f.index(424, first_measured - 1)], 0);
  const double y_first = (first_measured + 0.5 - 240) / 612.0;
  const double z_first = height / (std::cos(theta) * y_first - std::sin(theta));
  EXPECT_LE(z_first, max_range);
  EXPECT_NEAR(f.depth_mm[f.index(424, first_measured)], 1000 * z_first, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Pitches, HorizonTest, ::testing::Values(-0.15, 0.0, 0.12));

TEST(RgbdRenderer, WaterDepthIsTheRayPlaneIntersection) {
  RgbdRendererParams p = quiet_params();
  p.mount.pitch_rad = -0.2;
  RgbdRenderer renderer(p, 1);
  const Frame f = renderer.render(Scene{}, 0);
  for (int v : {300, 400, 479}) {
    const double y_n = (v + 0.5 - 240) / 612.0;
    const double z = 0.2 / (std::cos(-0.2) * y_n - std::sin(-0.2));
    for (int u : {0, 424, 847}) EXPECT_NEAR(f.depth_mm[f.index(u, v)], 1000 * z, 1.0);
  }
}

// Standard deviation (mm) of the measured depth over the pixels showing body id.
double depth_std_mm(const Frame& f, std::uint32_t id) {
  double sum = 0, sum_sq = 0;
  int n = 0;
  for (std::size_t p = 0; p < f.body_mask.size(); ++p) {
    if (f.body_mask[p] != id || f.depth_mm[p] == 0) continue;
    sum += f.depth_mm[p];
    sum_sq += double(f.depth_mm[p]) * f.depth_mm[p];
    ++n;
  }
  EXPECT_GT(n, 20000);
  const double mean = sum / n;
  return std::sqrt(sum_sq / n - mean * mean);
}

TEST(RgbdRenderer, DepthNoiseGrowsWithRangeSquared) {
  RgbdRendererParams p = quiet_params();
  p.depth.sigma_per_range2 = 0.0036;
  RgbdRenderer renderer(p, 11);
  std::array<double, 2> sigma{};
  const std::array<double, 2> range{2.0, 6.0};
  for (std::size_t i = 0; i < 2; ++i) {
    Scene scene;  // a wall facing the camera, its front face at the given range
    scene.bodies = {box_at(1, camera_x() + range[i] + 0.1, 0.0, 0.0, {0.2, 8.0, 2.0})};
    sigma[i] = depth_std_mm(renderer.render(scene, 0), 1);
    EXPECT_NEAR(sigma[i], 1000 * 0.0036 * range[i] * range[i], 0.04 * sigma[i]);
  }
  EXPECT_NEAR(sigma[1] / sigma[0], 9.0, 0.6);
}

TEST(RgbdRenderer, NearObjectCastsAStereoShadowOnItsLeftOnly) {
  RgbdRendererParams p = quiet_params();  // baseline 50 mm, on by default
  RgbdRenderer renderer(p, 1);
  Scene scene;  // a 0.5 m box 2 m ahead of a wall 6 m away
  scene.bodies = {box_at(1, camera_x() + 6.1, 0.0, 0.0, {0.2, 8.0, 2.0}),
                  box_at(2, camera_x() + 2.1, 0.0, 0.0, {0.2, 0.5, 0.5})};
  const Frame f = renderer.render(scene, 0);
  const int v = 235;
  int left = -1, right = -1;
  for (int u = 0; u < f.width(); ++u) {
    if (f.body_mask[f.index(u, v)] != 2) continue;
    if (left < 0) left = u;
    right = u;
  }
  ASSERT_GT(left, 20);
  const double band = 612 * 0.05 * (1 / 2.0 - 1 / 6.0);  // 10.2 px
  for (int u = left - int(band) + 1; u < left; ++u) EXPECT_EQ(f.depth_mm[f.index(u, v)], 0) << u;
  EXPECT_GT(f.depth_mm[f.index(left - int(band) - 1, v)], 5900);
  EXPECT_GT(f.depth_mm[f.index(left, v)], 1900);
  EXPECT_GT(f.depth_mm[f.index(right + 1, v)], 5900);  // no band on the right
  p.depth.stereo_baseline_m = 0;
  RgbdRenderer no_stereo(p, 1);
  EXPECT_GT(no_stereo.render(scene, 0).depth_mm[f.index(left - 3, v)], 5900);
}

TEST(RgbdRenderer, DropoutRateIsAsConfigured) {
  RgbdRendererParams p = quiet_params();
  p.depth.dropout_near = 0.1;
  p.depth.dropout_at_max_range = 0.1;
  RgbdRenderer renderer(p, 5);
  const Frame f = renderer.render(Scene{}, 0);
  int measurable = 0, missing = 0;
  for (int v = 300; v < 480; ++v) {  // all water within range
    for (int u = 0; u < 848; ++u) {
      ++measurable;
      missing += f.depth_mm[f.index(u, v)] == 0;
    }
  }
  EXPECT_NEAR(double(missing) / measurable, 0.1, 0.005);
}

TEST(RgbdRenderer, SameSeedAndStampGiveTheSameFrame) {
  const Scene scene = harbour_scene();
  RgbdRenderer a(RgbdRendererParams{}, 42);
  RgbdRenderer b(RgbdRendererParams{}, 42);
  RgbdRenderer c(RgbdRendererParams{}, 43);
  (void)b.render(scene, 999);  // history must not matter
  const Frame fa = a.render(scene, 1000);
  const Frame fb = b.render(scene, 1000);
  const Frame fc = c.render(scene, 1000);
  const Frame later = a.render(scene, 2000);
  EXPECT_EQ(fa.rgb, fb.rgb);
  EXPECT_EQ(fa.depth_mm, fb.depth_mm);
  EXPECT_EQ(fa.body_mask, fb.body_mask);
  EXPECT_NE(fa.depth_mm, fc.depth_mm);
  EXPECT_NE(fa.depth_mm, later.depth_mm);
  EXPECT_EQ(fa.body_mask, later.body_mask);
}

TEST(RgbdRenderer, MaskMatchesProjectedBoundingBoxOfARotatedBox) {
  RgbdRenderer renderer(quiet_params(), 1);
  const BodyDimensions d{1.0, 0.5, 0.4};
  const double x = camera_x() + 4.0, y = 0.5, psi = 0.6;
  Scene scene;
  scene.bodies = {box_at(2, x, y, psi, d)};
  const Frame f = renderer.render(scene, 0);
  double u_min = 1e9, u_max = -1e9, v_min = 1e9, v_max = -1e9;
  for (double sx : {-0.5, 0.5}) {
    for (double sy : {-0.5, 0.5}) {
      for (double z : {0.0, -d.height_m}) {
        const Eigen::Vector3d corner(
            x + std::cos(psi) * sx * d.length_m - std::sin(psi) * sy * d.beam_m,
            y + std::sin(psi) * sx * d.length_m + std::cos(psi) * sy * d.beam_m, z);
        const Eigen::Vector2d uv = project(f.intrinsics, f.camera_pose.to_optical(corner));
        u_min = std::min(u_min, uv.x()), u_max = std::max(u_max, uv.x());
        v_min = std::min(v_min, uv.y()), v_max = std::max(v_max, uv.y());
      }
    }
  }
  const PixelBox box = mask_box(f, 2);
  // Pixel i is covered when its centre i + 0.5 is inside.
  EXPECT_NEAR(box.u_min, std::ceil(u_min - 0.5), 1);
  EXPECT_NEAR(box.u_max, std::ceil(u_max - 0.5) - 1, 1);
  EXPECT_NEAR(box.v_min, std::ceil(v_min - 0.5), 1);
  EXPECT_NEAR(box.v_max, std::ceil(v_max - 0.5) - 1, 1);
}

TEST(RgbdRenderer, VesselMaskStaysInsideItsProjectedEnvelope) {
  RgbdRenderer renderer(quiet_params(), 1);
  const Body tug = default_body(6, BodyClass::kTugboat, camera_x() + 3.0, -0.4, 1.0);
  Scene scene;
  scene.bodies = {tug};
  const Frame f = renderer.render(scene, 0);
  const PixelBox box = mask_box(f, 6);
  ASSERT_GT(box.count, 1000);
  // Envelope: the hull's length x beam footprint up to 3.2 hull heights (wheelhouse, mast).
  const BodyDimensions& d = tug.dimensions;
  double u_min = 1e9, u_max = -1e9, v_min = 1e9;
  for (double sx : {-0.5, 0.5}) {
    for (double sy : {-0.5, 0.5}) {
      for (double z : {0.0, -2.9 * d.height_m}) {
        const Eigen::Vector3d c(tug.x_m + std::cos(tug.psi_rad) * sx * d.length_m -
                                    std::sin(tug.psi_rad) * sy * d.beam_m,
                                tug.y_m + std::sin(tug.psi_rad) * sx * d.length_m +
                                    std::cos(tug.psi_rad) * sy * d.beam_m,
                                z);
        const Eigen::Vector2d uv = project(f.intrinsics, f.camera_pose.to_optical(c));
        u_min = std::min(u_min, uv.x()), u_max = std::max(u_max, uv.x());
        v_min = std::min(v_min, uv.y());
      }
    }
  }
  EXPECT_GE(box.u_min, std::floor(u_min) - 1);
  EXPECT_LE(box.u_max, std::ceil(u_max) + 1);
  EXPECT_GE(box.v_min, std::floor(v_min) - 1);
  // The mast reaches 2.8 hull heights: the mask's top is close to the envelope's top.
  EXPECT_LT(box.v_min, v_min + 15);
}

TEST(RgbdRenderer, NearerBodyOccludesFartherOne) {
  RgbdRenderer renderer(quiet_params(), 1);
  Scene scene;
  scene.bodies = {box_at(1, camera_x() + 6.0, 0.0, 0.0, {0.5, 2.0, 1.0}),
                  box_at(2, camera_x() + 3.0, 0.0, 0.0, {0.5, 0.5, 0.5})};
  const Frame f = renderer.render(scene, 0);
  EXPECT_EQ(f.body_mask[f.index(424, 240)], 2u);
  EXPECT_NEAR(f.depth_mm[f.index(424, 240)], 2750, 1);
  // Near box spans +-56 px around the centre, the far one +-106 px.
  EXPECT_EQ(f.body_mask[f.index(424 + 80, 240)], 1u);
  EXPECT_NEAR(f.depth_mm[f.index(424 + 80, 240)], 5750, 1);
}

// Mean colour over the pixels of body id.
std::array<double, 3> mean_colour(const Frame& f, std::uint32_t id) {
  std::array<double, 3> sum{};
  int n = 0;
  for (std::size_t p = 0; p < f.body_mask.size(); ++p) {
    if (f.body_mask[p] != id) continue;
    for (int c = 0; c < 3; ++c) sum[std::size_t(c)] += f.rgb[3 * p + std::size_t(c)];
    ++n;
  }
  for (double& s : sum) s /= std::max(n, 1);
  return sum;
}

TEST(RgbdRenderer, ClassesHaveTheirOwnShapesAndColours) {
  RgbdRenderer renderer(quiet_params(), 1);
  Scene scene;  // both broadside-on at 3 m
  scene.bodies = {default_body(1, BodyClass::kTugboat, camera_x() + 3.0, -0.9, 1.5708),
                  default_body(2, BodyClass::kOffshoreVessel, camera_x() + 3.0, 0.9, 1.5708)};
  const Frame f = renderer.render(scene, 0);
  const auto tug = mean_colour(f, 1), offshore = mean_colour(f, 2);
  EXPECT_GT(tug[0], tug[2] + 20);            // red hull
  EXPECT_GT(offshore[2], offshore[0] + 20);  // blue hull
  const PixelBox t = mask_box(f, 1), o = mask_box(f, 2);
  EXPECT_GT(o.u_max - o.u_min, 1.25 * (t.u_max - t.u_min));  // offshore vessel is longer
}

TEST(RgbdRenderer, CameraPoseFollowsShipAndMount) {
  CameraMount mount;
  mount.pitch_rad = 0.1;
  const CameraPose pose = camera_pose(mount, {1.0, 2.0, 1.5707963267948966});
  EXPECT_NEAR(pose.position_ned_m.x(), 1.0, 1e-12);
  EXPECT_NEAR(pose.position_ned_m.y(), 2.0 + mount.x_m, 1e-12);
  EXPECT_NEAR(pose.position_ned_m.z(), mount.z_m, 1e-12);
  const Eigen::Vector3d forward = pose.world_from_optical * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(forward.y(), std::cos(0.1), 1e-12);   // looking east
  EXPECT_NEAR(forward.z(), -std::sin(0.1), 1e-12);  // and up
  const Eigen::Vector3d right = pose.world_from_optical * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(right.z(), 0.0, 1e-12);   // never rolls
  EXPECT_NEAR(right.x(), -1.0, 1e-12);  // facing east, right is south
  const auto q = pose.orientation_wxyz();
  const Eigen::Quaterniond back(q[0], q[1], q[2], q[3]);
  EXPECT_NEAR(back.norm(), 1.0, 1e-12);
  EXPECT_TRUE(back.toRotationMatrix().isApprox(pose.world_from_optical, 1e-12));
}

TEST(RgbdRenderer, RejectsBadBodiesAndParameters) {
  RgbdRenderer renderer(RgbdRendererParams{}, 1);
  Scene scene;
  scene.bodies = {default_body(kNoBody, BodyClass::kTugboat, 3, 0, 0)};
  EXPECT_THROW((void)renderer.render(scene, 0), std::invalid_argument);
  scene.bodies[0].id = 1;
  scene.bodies[0].dimensions.beam_m = std::nan("");
  EXPECT_THROW((void)renderer.render(scene, 0), std::invalid_argument);
  RgbdRendererParams p;
  p.mount.z_m = 0.1;  // below the water
  try {
    RgbdRenderer bad(p, 1);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mount.z_m"), std::string::npos);
  }
}

TEST(RgbdRenderer, MaskCanBeSwitchedOff) {
  RgbdRendererParams p;
  p.body_mask = false;
  RgbdRenderer renderer(p, 1);
  const Frame f = renderer.render(five_vessel_scene(), 0);
  EXPECT_TRUE(f.body_mask.empty());
  EXPECT_EQ(f.depth_mm.size(), 848u * 480u);
}

TEST(RgbdRenderer, FiveVesselSceneShowsEveryVessel) {
  RgbdRenderer renderer(RgbdRendererParams{}, 3);
  const Frame f = renderer.render(five_vessel_scene(), 0);
  for (std::uint32_t id = 1; id <= 5; ++id) EXPECT_GT(mask_box(f, id).count, 200) << id;
}

TEST(RgbdRenderer, RandomScenesGiveOnlyPlausibleDepthsAndKnownIds) {
  RgbdRenderer renderer(RgbdRendererParams{}, 9);
  std::mt19937 rng(123);
  std::uniform_real_distribution<double> pos(-4.0, 12.0), angle(-3.2, 3.2), size(0.05, 6.0);
  std::uniform_int_distribution<int> cls(0, 2);
  const DepthNoiseModel& noise = renderer.params().depth;
  for (int frame = 0; frame < 10; ++frame) {
    Scene scene;  // includes bodies around, behind and straddling the camera
    scene.own_ship = {pos(rng) * 0.1, pos(rng) * 0.1, angle(rng)};
    std::set<std::uint32_t> ids{kNoBody};
    for (std::uint32_t id = 1; id <= 12; ++id) {
      Body b =
          default_body(id, static_cast<BodyClass>(cls(rng)), pos(rng), pos(rng) * 0.5, angle(rng));
      b.dimensions = {size(rng), size(rng) * 0.3, size(rng) * 0.1};
      scene.bodies.push_back(b);
      ids.insert(id);
    }
    const Frame f = renderer.render(scene, frame);
    const double sigma_max = noise.sigma_per_range2 * noise.max_range_m * noise.max_range_m;
    for (std::size_t p = 0; p < f.depth_mm.size(); ++p) {
      ASSERT_TRUE(ids.count(f.body_mask[p])) << p;
      if (f.depth_mm[p] == 0) continue;
      ASSERT_GT(f.depth_mm[p], 1000 * (noise.min_range_m - 5 * sigma_max) - 1) << p;
      ASSERT_LT(f.depth_mm[p], 1000 * (noise.max_range_m + 5 * sigma_max) + 1) << p;
    }
  }
}

}  // namespace
}  // namespace helmsman::camera
