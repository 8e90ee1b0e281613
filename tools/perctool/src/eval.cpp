#include "eval.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "helmsman/camera/rgbd_renderer.hpp"
#include "helmsman/frame_folder/frame_folder.hpp"
#include "helmsman/perception/pipeline.hpp"

namespace helmsman::perctool {
namespace {

namespace cam = helmsman::camera;
namespace per = helmsman::perception;
using nlohmann::json;
constexpr double kPi = std::numbers::pi;

// Range bands of the report, m (ground-truth range from the camera to the body centre).
const std::vector<double>& band_edges(World w) {
  static const std::vector<double> kBasin = {1.0, 2.0, 4.0, 6.0, 8.0, 10.0001};
  static const std::vector<double> kHard = {1.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 15.0001};
  return w == World::kHard ? kHard : kBasin;
}
constexpr double kTargetRange = 8.0;      // position RMSE target holds within this range, m
constexpr int kMinVisiblePixels = 100;    // fewer mask pixels: not counted as ground truth
constexpr double kMinVisibleShare = 0.5;  // of an occluded vessel's unoccluded pixels
constexpr double kMatchIou = 0.5;
// Or: the detection box lies this much inside the ground truth's and covers this much of
// it. A low hull's box loses its bottom rows (pixels within min_height_m of the water do
// not stand on it) and the mast, which costs a 20 px tall box the IoU alone.
constexpr double kMatchInside = 0.8, kMatchCover = 0.3;

// Match quality of a detection box against a ground-truth box: the IoU, or kMatchIou when
// the containment rule holds (0 when neither).
double match_score(const per::ImageBox& gt, const per::ImageBox& det) {
  const double iou = per::intersection_over_union(gt, det);
  if (iou >= kMatchIou) return iou;
  const per::ImageBox both{std::max(gt.u_min, det.u_min), std::max(gt.v_min, det.v_min),
                           std::min(gt.u_max, det.u_max), std::min(gt.v_max, det.v_max)};
  const double inter = double(both.area());
  const bool inside = inter >= kMatchInside * double(det.area()) &&
                      inter >= kMatchCover * double(gt.area()) && det.area() > 0;
  return inside ? kMatchIou : 0.0;
}
constexpr std::uint32_t kFirstBaitId = 100;  // bodies from here on are not vessels

struct GroundTruth {
  cam::Body body;
  double range_m = 0.0;
  per::ImageBox box;
  int pixels = 0;
  bool scored = true;  // false: too occluded to score; a detection of it is no error either
};

struct Tally {
  int gt = 0, matched = 0, class_ok = 0, heading_ok = 0, axis_ok = 0;
  int detections = 0, false_positives = 0;
  double position_se = 0.0, length_ae = 0.0, beam_ae = 0.0;
  std::vector<double> heading_errors;

  void add(const Tally& o) {
    gt += o.gt;
    matched += o.matched;
    class_ok += o.class_ok;
    heading_ok += o.heading_ok;
    axis_ok += o.axis_ok;
    detections += o.detections;
    false_positives += o.false_positives;
    position_se += o.position_se;
    length_ae += o.length_ae;
    beam_ae += o.beam_ae;
    heading_errors.insert(heading_errors.end(), o.heading_errors.begin(), o.heading_errors.end());
  }
};

double ratio(int a, int b) { return b > 0 ? double(a) / b : 0.0; }

int band_of(const std::vector<double>& edges, double range_m) {
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    if (range_m < edges[i + 1]) return int(i);
  }
  return int(edges.size()) - 2;
}

cam::BodyClass class_for(std::size_t k) {
  return k % 2 == 0 ? cam::BodyClass::kTugboat : cam::BodyClass::kOffshoreVessel;
}

// Angular half-width of a body seen from range_m, rad.
double angular_radius(const cam::BodyDimensions& d, double range_m) {
  const double radius = 0.5 * std::hypot(d.length_m, d.beam_m);
  return std::asin(std::min(1.0, radius / range_m));
}

// Any hull paint: hue anywhere, from greyish to saturated, dark to light.
cam::Rgb8 random_paint(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double h = 6 * unit(rng), s = 0.15 + 0.8 * unit(rng), v = 0.3 + 0.65 * unit(rng);
  const double c = v * s, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1)), m = v - c;
  const int sector = int(h) % 6;
  const std::array<std::array<double, 3>, 6> rgb = {
      {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}}};
  const auto level = [&](double t) { return std::uint8_t(std::lround(255 * (t + m))); };
  const auto& p = rgb[std::size_t(sector)];
  return {level(p[0]), level(p[1]), level(p[2])};
}

struct Placer {
  std::mt19937_64& rng;
  const cam::CameraPose& pose;
  double axis_rad, half_fov_rad;
  std::vector<std::pair<double, double>> taken{};  // azimuth intervals, rad
  std::vector<double> taken_range{};               // their ranges, m

  double unit() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); }
  // Azimuth in view with the body's extent clear of every other's, or, when occlusion is
  // allowed, behind or in front of one by at least min_range_gap_m. NaN: no place.
  double azimuth(double range_m, double ar, bool allow_occlusion, double min_range_gap_m) {
    const double limit = std::max(0.0, half_fov_rad - ar);
    const double az = (2 * unit() - 1) * limit;
    for (std::size_t k = 0; k < taken.size(); ++k) {
      const bool apart = az + ar < taken[k].first || az - ar > taken[k].second;
      if (apart) continue;
      if (!allow_occlusion || std::abs(range_m - taken_range[k]) < min_range_gap_m) return NAN;
    }
    taken.emplace_back(az - ar, az + ar);
    taken_range.push_back(range_m);
    return az;
  }
  cam::Body body_at(std::uint32_t id, cam::BodyClass c, double range_m, double az, double psi) {
    const double world_az = axis_rad + az;
    return cam::default_body(id, c, pose.position_ned_m.x() + range_m * std::cos(world_az),
                             pose.position_ned_m.y() + range_m * std::sin(world_az), psi);
  }
};

// Non-vessel bait for the hard world: buoys, floating debris, sometimes a quay wall across
// the far side. Ids from kFirstBaitId.
void add_bait(Placer& at, cam::Scene& scene, double wall_range_m) {
  std::uint32_t id = kFirstBaitId + 1;  // kFirstBaitId: the quay wall
  if (wall_range_m > 0) {
    cam::Body wall = at.body_at(kFirstBaitId, cam::BodyClass::kStaticBox, wall_range_m,
                                (2 * at.unit() - 1) * 0.2, 0.0);
    wall.psi_rad = at.axis_rad + kPi / 2 + (2 * at.unit() - 1) * 0.3;
    wall.dimensions = {4.0 + 6.0 * at.unit(), 0.6, 0.2 + 0.2 * at.unit()};
    wall.colour = cam::Rgb8{128, 124, 118};
    scene.bodies.push_back(wall);
  }
  const int count = int(at.unit() * 4);  // 0..3
  for (int k = 0; k < count; ++k) {
    const bool buoy = at.unit() < 0.5;
    // Model scale (1:30): a 2-3 m harbour buoy is 6-12 cm across.
    cam::BodyDimensions d =
        buoy ? cam::BodyDimensions{0.06 + 0.06 * at.unit(), 0.06 + 0.06 * at.unit(),
                                   0.10 + 0.15 * at.unit()}
             : cam::BodyDimensions{0.15 + 0.35 * at.unit(), 0.04 + 0.15 * at.unit(),
                                   0.01 + 0.025 * at.unit()};
    const double range = 1.0 + (wall_range_m > 0 ? wall_range_m - 3.0 : 13.0) * at.unit();
    const double az = at.azimuth(range, angular_radius(d, range) + 0.02, false, 0.0);
    if (std::isnan(az)) continue;
    cam::Body b = at.body_at(id++, cam::BodyClass::kStaticBox, range, az, 2 * kPi * at.unit());
    b.dimensions = d;
    b.colour = buoy ? cam::Rgb8{240, 180, 20} : random_paint(at.rng);
    scene.bodies.push_back(b);
  }
}

// One to three vessels per frame, both classes, all headings. Basin: ranges 1-10 m, known
// paints, azimuth extents apart (no occlusion). Hard: ranges 1-15 m, any paint, vessels may
// hide each other if at least 2 m apart in range, plus bait.
cam::Scene make_scene(std::mt19937_64& rng, int index, std::size_t& class_counter,
                      const cam::RgbdRendererParams& rp, World world) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const bool hard = world == World::kHard;
  cam::Scene scene;
  scene.own_ship = {10 * unit(rng) - 5, 10 * unit(rng) - 5, 2 * kPi * unit(rng) - kPi};
  const cam::CameraPose pose = cam::camera_pose(rp.mount, scene.own_ship);
  Placer at{rng, pose, scene.own_ship.psi_rad + rp.mount.yaw_rad,
            std::atan(rp.intrinsics.width_px / 2.0 / rp.intrinsics.fx_px)};
  const double max_range = hard ? 15.0 : 10.0;
  const double wall_range = hard && unit(rng) < 0.3 ? 9.0 + 6.0 * unit(rng) : 0.0;
  const double vessel_range = wall_range > 0 ? wall_range - 2.5 : max_range;
  const int wanted = 1 + index % 3;
  for (int attempt = 0; attempt < 60 && int(scene.bodies.size()) < wanted; ++attempt) {
    const cam::BodyClass c = class_for(class_counter);
    const double range = 1.0 + (vessel_range - 1.0) * unit(rng);
    const double ar = angular_radius(cam::default_dimensions(c), range) + 0.03;
    const double az = at.azimuth(range, ar, hard, 2.0);
    if (std::isnan(az)) continue;
    cam::Body b =
        at.body_at(std::uint32_t(scene.bodies.size() + 1), c, range, az, 2 * kPi * unit(rng) - kPi);
    if (hard) b.colour = random_paint(rng);
    scene.bodies.push_back(b);
    ++class_counter;
  }
  if (hard) add_bait(at, scene, wall_range);
  return scene;
}

int mask_pixels(const cam::Frame& f, std::uint32_t id, per::ImageBox* box) {
  int pixels = 0;
  for (int v = 0; v < f.height(); ++v) {
    for (int u = 0; u < f.width(); ++u) {
      if (f.body_mask[f.index(u, v)] != id) continue;
      if (box != nullptr) {
        *box = {std::min(box->u_min, u), std::min(box->v_min, v), std::max(box->u_max, u + 1),
                std::max(box->v_max, v + 1)};
      }
      ++pixels;
    }
  }
  return pixels;
}

// Whether another body shows within a pixel of box (it may hide part of this one).
bool touched_by_other(const cam::Frame& f, const per::ImageBox& box, std::uint32_t id) {
  for (int v = std::max(0, box.v_min - 2); v < std::min(f.height(), box.v_max + 2); ++v) {
    for (int u = std::max(0, box.u_min - 2); u < std::min(f.width(), box.u_max + 2); ++u) {
      const std::uint32_t m = f.body_mask[f.index(u, v)];
      if (m != cam::kNoBody && m != id) return true;
    }
  }
  return false;
}

// Vessels with enough visible pixels; an occluded one is scored only if at least half of
// what it would show alone is visible (the solo render, same stamp and camera motion).
std::vector<GroundTruth> ground_truth(const cam::Scene& scene, const cam::Frame& f,
                                      cam::RgbdRenderer& renderer) {
  std::vector<GroundTruth> gts;
  cam::Frame solo_frame;
  for (const cam::Body& b : scene.bodies) {
    if (b.id >= kFirstBaitId) continue;
    GroundTruth g{b,
                  std::hypot(b.x_m - f.camera_pose.position_ned_m.x(),
                             b.y_m - f.camera_pose.position_ned_m.y()),
                  {f.width(), f.height(), 0, 0},
                  0};
    g.pixels = mask_pixels(f, b.id, &g.box);
    if (g.pixels < kMinVisiblePixels) continue;
    if (!touched_by_other(f, g.box, b.id)) {
      gts.push_back(g);
      continue;
    }
    cam::Scene solo = scene;
    solo.bodies = {b};
    renderer.render(solo, f.stamp_ns, solo_frame);
    const int alone = mask_pixels(solo_frame, b.id, nullptr);
    g.scored = g.pixels >= kMinVisibleShare * alone;
    gts.push_back(g);
  }
  return gts;
}

per::VesselClass to_perception(cam::BodyClass c) {
  return c == cam::BodyClass::kTugboat ? per::VesselClass::kTugboat
                                       : per::VesselClass::kOffshoreVessel;
}

bool vessel_report(const per::ObjectEstimate& e) {
  return e.vessel_class != per::VesselClass::kUnknown;
}

// Greedy one-to-one matching by image-box IoU of the vessel reports (an estimate of class
// unknown is an obstacle, not a vessel); returns for each ground truth the estimate.
std::vector<int> match(const std::vector<GroundTruth>& gts,
                       const std::vector<per::ObjectEstimate>& est) {
  std::vector<std::tuple<double, int, int>> pairs;
  for (std::size_t g = 0; g < gts.size(); ++g) {
    for (std::size_t e = 0; e < est.size(); ++e) {
      if (!vessel_report(est[e])) continue;
      const double score = match_score(gts[g].box, est[e].detection.box);
      if (score >= kMatchIou) pairs.emplace_back(score, int(g), int(e));
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return a > b; });
  std::vector<int> of_gt(gts.size(), -1);
  std::vector<char> used(est.size(), 0);
  for (const auto& [iou, g, e] : pairs) {
    if (of_gt[std::size_t(g)] >= 0 || used[std::size_t(e)]) continue;
    of_gt[std::size_t(g)] = e;
    used[std::size_t(e)] = 1;
  }
  return of_gt;
}

void score_match(const GroundTruth& g, const per::ObjectEstimate& e, Tally& t, bool verbose) {
  ++t.matched;
  t.class_ok += e.vessel_class == to_perception(g.body.body_class);
  const double err = std::abs(per::wrap_angle(e.heading_rad - g.body.psi_rad));
  t.heading_errors.push_back(err);
  t.heading_ok += err < kPi / 8;
  t.axis_ok += std::min(err, kPi - err) < kPi / 8;
  const double dp = std::hypot(e.position_ne_m.x() - g.body.x_m, e.position_ne_m.y() - g.body.y_m);
  t.position_se += dp * dp;
  t.length_ae += std::abs(e.length_m - g.body.dimensions.length_m);
  t.beam_ae += std::abs(e.beam_m - g.body.dimensions.beam_m);
  if (verbose) {
    std::cerr << "  " << (g.body.body_class == cam::BodyClass::kTugboat ? "tug " : "osv ")
              << "r=" << g.range_m << " psi=" << g.body.psi_rad << " est=" << e.heading_rad
              << " err=" << err << " dp=" << dp << " class=" << per::to_string(e.vessel_class)
              << " flip=" << e.flip_margin << " cost=" << e.shape_cost << " h=" << e.height_m
              << "\n";
  }
}

json tally_json(const Tally& t) {
  std::vector<double> h = t.heading_errors;
  double median = 0.0;
  if (!h.empty()) {
    std::nth_element(h.begin(), h.begin() + std::ptrdiff_t(h.size() / 2), h.end());
    median = h[h.size() / 2];
  }
  const double n = std::max(1, t.matched);
  return {{"ground_truths", t.gt},
          {"recall", ratio(t.matched, t.gt)},
          {"class_accuracy", ratio(t.class_ok, t.matched)},
          {"orientation_recall_pi8", ratio(t.heading_ok, t.gt)},
          {"axis_recall_pi8", ratio(t.axis_ok, t.gt)},
          {"heading_error_median_rad", median},
          {"position_rmse_m", std::sqrt(t.position_se / n)},
          {"length_mae_m", t.length_ae / n},
          {"beam_mae_m", t.beam_ae / n},
          {"false_positives", t.false_positives}};
}

// The body most seen inside box (kNoBody: water, sky, noise).
std::uint32_t body_in(const cam::Frame& f, const per::ImageBox& box) {
  std::map<std::uint32_t, int> seen;
  for (int v = std::max(0, box.v_min); v < std::min(f.height(), box.v_max); ++v) {
    for (int u = std::max(0, box.u_min); u < std::min(f.width(), box.u_max); ++u)
      ++seen[f.body_mask[f.index(u, v)]];
  }
  seen.erase(cam::kNoBody);
  std::uint32_t best = cam::kNoBody;
  int most = 0;
  for (const auto& [id, n] : seen) {
    if (n > most) {
      best = id;
      most = n;
    }
  }
  return best;
}

// A missed vessel and what perception made of its pixels instead (objects whose boxes
// overlap its box, of any class): tells a detector miss from a classifier reject.
void report_miss(const GroundTruth& g, const std::vector<per::ObjectEstimate>& est) {
  std::cerr << "  MISSED " << (g.body.body_class == cam::BodyClass::kTugboat ? "tug" : "osv")
            << " r=" << g.range_m << " pixels=" << g.pixels << " box " << g.box.u_min << ","
            << g.box.v_min << "-" << g.box.u_max << "," << g.box.v_max << "\n";
  for (const per::ObjectEstimate& e : est) {
    const double iou = per::intersection_over_union(g.box, e.detection.box);
    if (iou <= 0.0) continue;
    const per::ImageBox& b = e.detection.box;
    std::cerr << "    overlapped by " << per::to_string(e.vessel_class) << " box " << b.u_min << ","
              << b.v_min << "-" << b.u_max << "," << b.v_max << " iou=" << iou
              << " points=" << e.points << " cost=" << e.shape_cost << " h=" << e.height_m
              << " length=" << e.length_m << " beam=" << e.beam_m << "\n";
  }
}

void report_frame(int index, const cam::Frame& frame, const std::vector<GroundTruth>& gts,
                  const std::vector<per::ObjectEstimate>& est, const std::vector<int>& of_gt) {
  std::cerr << "frame " << index << ": " << gts.size() << " gt, " << est.size() << " est\n";
  for (std::size_t e = 0; e < est.size(); ++e) {
    if (std::find(of_gt.begin(), of_gt.end(), int(e)) != of_gt.end()) continue;
    if (!vessel_report(est[e])) continue;
    const per::ImageBox& b = est[e].detection.box;
    double best_iou = 0.0;
    for (const GroundTruth& g : gts)
      best_iou = std::max(best_iou, per::intersection_over_union(g.box, b));
    std::cerr << "  FALSE POSITIVE box " << b.u_min << "," << b.v_min << "-" << b.u_max << ","
              << b.v_max << " class=" << per::to_string(est[e].vessel_class)
              << " r=" << est[e].range_m << " points=" << est[e].points << " best_iou=" << best_iou
              << " cost=" << est[e].shape_cost << " h=" << est[e].height_m
              << " body=" << body_in(frame, b) << "\n";
  }
}

std::unique_ptr<per::BearingEstimator> make_bearing(const std::string& name,
                                                    const per::PerceptionParams& p) {
  if (name == "pca") return std::make_unique<per::PcaBearingEstimator>();
  return std::make_unique<per::ProfileFitBearingEstimator>(p.bearing);
}

}  // namespace

EvalTargets default_targets(World world) {
  EvalTargets t;
  if (world == World::kHard) {
    t.recall = 0.95;
    t.orientation_recall_pi8 = 0.85;
  }
  return t;
}

namespace {

struct FrameCounts {
  int vessel_reports = 0, false_positives = 0, non_vessel_reports = 0;
};

// Vessel reports matched to no scored ground truth and to no occluded vessel either.
FrameCounts count_reports(const std::vector<GroundTruth>& gts,
                          const std::vector<per::ObjectEstimate>& est,
                          const std::vector<int>& of_gt) {
  FrameCounts c;
  for (std::size_t e = 0; e < est.size(); ++e) {
    if (!vessel_report(est[e])) {
      ++c.non_vessel_reports;
      continue;
    }
    const auto g = std::find(of_gt.begin(), of_gt.end(), int(e));
    if (g != of_gt.end()) {
      c.vessel_reports += gts[std::size_t(g - of_gt.begin())].scored ? 1 : 0;
      continue;
    }
    ++c.vessel_reports;
    ++c.false_positives;
  }
  return c;
}

}  // namespace

namespace {

// Ground truth of a frame read from a folder: the same rule as for a rendered one (vessels
// with enough mask pixels), the occlusion verdict as the writer recorded it.
std::vector<GroundTruth> ground_truth(const frame_folder::FolderFrame& f) {
  std::vector<GroundTruth> gts;
  for (const frame_folder::TruthBody& t : *f.truth) {
    const cam::Body& b = t.body;
    if (b.id >= kFirstBaitId) continue;
    GroundTruth g{b,
                  std::hypot(b.x_m - f.frame.camera_pose.position_ned_m.x(),
                             b.y_m - f.frame.camera_pose.position_ned_m.y()),
                  {f.frame.width(), f.frame.height(), 0, 0},
                  0,
                  t.scored};
    g.pixels = mask_pixels(f.frame, b.id, &g.box);
    if (g.pixels >= kMinVisiblePixels) gts.push_back(g);
  }
  return gts;
}

// The bodies of a rendered scene as a folder's ground truth, with each vessel's occlusion
// verdict (a vessel not among gts has too few pixels to count either way).
std::vector<frame_folder::TruthBody> folder_truth(const cam::Scene& scene,
                                                  const std::vector<GroundTruth>& gts) {
  std::vector<frame_folder::TruthBody> out;
  for (const cam::Body& b : scene.bodies) {
    bool scored = true;
    for (const GroundTruth& g : gts) {
      if (g.body.id == b.id) scored = g.scored;
    }
    out.push_back({b, scored});
  }
  return out;
}

// The frames scored, one at a time: rendered from the seed, or read from a folder.
class FrameSource {
 public:
  explicit FrameSource(const EvalOptions& o) : o_(o) {
    if (!o.from_dir.empty()) {
      sidecars_ = frame_folder::list_frames(o.from_dir);
      return;
    }
    rp_ = o.world == World::kHard ? cam::hard_world_params() : cam::RgbdRendererParams{};
    rp_.body_mask = true;
    renderer_.emplace(rp_, o.seed);
    rng_.seed(o.seed);
  }
  int frames() const {
    return o_.from_dir.empty() ? o_.frames : static_cast<int>(sidecars_.size());
  }
  // Frame i and its scored ground truth.
  std::vector<GroundTruth> next(int i, cam::Frame& frame) {
    if (!o_.from_dir.empty()) {
      frame_folder::FolderFrame f = frame_folder::read_frame(sidecars_[std::size_t(i)]);
      if (!f.truth)
        throw frame_folder::FolderError(sidecars_[std::size_t(i)] + ": no ground truth");
      auto gts = ground_truth(f);
      frame = std::move(f.frame);
      return gts;
    }
    const cam::Scene scene = make_scene(rng_, i, class_counter_, rp_, o_.world);
    renderer_->render(scene, std::int64_t(i) * 33'333'333, frame);
    auto gts = ground_truth(scene, frame, *renderer_);
    if (!o_.write_dir.empty()) {
      frame_folder::write_frame(o_.write_dir, i, {frame, "d435i", folder_truth(scene, gts)});
    }
    return gts;
  }

 private:
  const EvalOptions& o_;
  std::vector<std::string> sidecars_;
  cam::RgbdRendererParams rp_;
  std::optional<cam::RgbdRenderer> renderer_;
  std::mt19937_64 rng_;
  std::size_t class_counter_ = 0;
};

}  // namespace

json run_eval(const EvalOptions& o, const EvalTargets& targets) {
  const bool hard = o.world == World::kHard;
  FrameSource source(o);
  const per::PerceptionParams params = per::load_perception_params(o.config_path);
  per::PerceptionPipeline pipeline(params,
                                   per::make_detector(params.detector, params.learned_detector),
                                   make_bearing(o.bearing, params));
  const std::vector<double>& edges = band_edges(o.world);
  std::vector<Tally> bands(edges.size() - 1);
  Tally within_target;
  FrameCounts totals;
  cam::Frame frame;
  for (int i = 0; i < source.frames(); ++i) {
    const std::vector<GroundTruth> gts = source.next(i, frame);
    pipeline.reset();  // independent frames: no temporal history
    const auto& est = pipeline.observe(frame);
    const std::vector<int> of_gt = match(gts, est);
    const FrameCounts c = count_reports(gts, est, of_gt);
    totals.vessel_reports += c.vessel_reports;
    totals.false_positives += c.false_positives;
    totals.non_vessel_reports += c.non_vessel_reports;
    if (o.verbose) report_frame(i, frame, gts, est, of_gt);
    const int step = std::max(1, source.frames() / 10);  // progress: every tenth
    if ((i + 1) % step == 0)
      std::cerr << "eval: " << i + 1 << "/" << source.frames() << " frames\n";
    for (std::size_t g = 0; g < gts.size(); ++g) {
      if (!gts[g].scored) continue;
      Tally t;
      t.gt = 1;
      if (of_gt[g] >= 0)
        score_match(gts[g], est[std::size_t(of_gt[g])], t, o.verbose);
      else if (o.verbose)
        report_miss(gts[g], est);
      bands[std::size_t(band_of(edges, gts[g].range_m))].add(t);
      if (gts[g].range_m <= kTargetRange) within_target.add(t);
    }
  }
  Tally all;
  json by_range = json::array();
  for (std::size_t b = 0; b < bands.size(); ++b) {
    all.add(bands[b]);
    json j = tally_json(bands[b]);
    j["range_m"] = {edges[b], std::round(edges[b + 1])};
    by_range.push_back(j);
  }
  all.false_positives = totals.false_positives;
  json out = tally_json(all);
  out["world"] = hard ? "hard" : "basin";
  out["frames"] = source.frames();
  out["seed"] = o.seed;
  if (!o.from_dir.empty()) out["from"] = o.from_dir;
  out["bearing_estimator"] = o.bearing;
  out["config"] = o.config_path;
  out["detections"] = totals.vessel_reports;
  out["non_vessel_reports"] = totals.non_vessel_reports;
  out["precision"] = ratio(totals.vessel_reports - totals.false_positives, totals.vessel_reports);
  out["position_rmse_all_m"] = out["position_rmse_m"];
  out["position_rmse_m"] =
      std::sqrt(within_target.position_se / std::max(1, within_target.matched));
  out["position_rmse_within_m"] = kTargetRange;
  out["by_range"] = by_range;
  const auto met = [&](const char* key, double target, bool at_least) {
    const double v = out[key].get<double>();
    const bool ok = at_least ? v >= target : v <= target;
    out["targets"][key] = {{"target", target}, {"met", ok}};
    return ok;
  };
  const bool ok = met("recall", targets.recall, true) & met("precision", targets.precision, true) &
                  met("orientation_recall_pi8", targets.orientation_recall_pi8, true) &
                  met("position_rmse_m", targets.position_rmse_m, false);
  out["targets_met"] = ok;
  return out;
}

}  // namespace helmsman::perctool
