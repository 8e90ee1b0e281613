#include "helmsman/perception/pipeline.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace helmsman::perception {
namespace {

void require(bool ok, const std::string& field, const std::string& why) {
  if (!ok) throw std::invalid_argument("perception parameter " + field + ": " + why);
}

double quantile_height(const std::vector<CloudPoint>& cloud, double q) {
  std::vector<double> h(cloud.size());
  std::transform(cloud.begin(), cloud.end(), h.begin(),
                 [](const CloudPoint& p) { return p.height_m; });
  auto it = h.begin() + std::ptrdiff_t(q * double(h.size() - 1));
  std::nth_element(h.begin(), it, h.end());
  return *it;
}

double high_quantile_height(const std::vector<CloudPoint>& cloud) {
  return quantile_height(cloud, 0.98);
}

// Extent across the line of sight (azimuth spread times range) and the longest extent of
// the footprint (along its principal axis), m.
struct Footprint {
  double width_m = 0.0, length_m = 0.0;
};

Footprint footprint_of(const std::vector<CloudPoint>& cloud, const Eigen::Vector2d& camera) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const CloudPoint& p : cloud) mean += p.ned_m.head<2>();
  mean /= double(cloud.size());
  const Eigen::Vector2d view = (mean - camera).normalized();
  const double reference = std::atan2(view.y(), view.x());
  double lo = 1e9, hi = -1e9;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const CloudPoint& p : cloud) {
    const Eigen::Vector2d q = p.ned_m.head<2>() - camera;
    const double a = wrap_angle(std::atan2(q.y(), q.x()) - reference);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
    const Eigen::Vector2d d = p.ned_m.head<2>() - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d axis = eig.eigenvectors().col(1);
  double u_lo = 1e9, u_hi = -1e9;
  for (const CloudPoint& p : cloud) {
    const double u = (p.ned_m.head<2>() - mean).dot(axis);
    u_lo = std::min(u_lo, u);
    u_hi = std::max(u_hi, u);
  }
  return {(hi - lo) * (mean - camera).norm(), u_hi - u_lo};
}

// Share of the object's azimuth bins (one processed pixel wide) whose highest point comes
// within tolerance_m of the object's top: about 1 for a wall or box (a flat top edge),
// well below for a vessel (hull ends at the freeboard, superstructure above).
double flat_top_share(const std::vector<CloudPoint>& cloud, const Eigen::Vector2d& camera,
                      double pixel_angle_rad, double top_m, double tolerance_m, int& bins) {
  std::vector<double> azimuths(cloud.size());
  double lo = 1e9;
  const Eigen::Vector2d first = cloud.front().ned_m.head<2>() - camera;
  const double reference = std::atan2(first.y(), first.x());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector2d q = cloud[i].ned_m.head<2>() - camera;
    azimuths[i] = wrap_angle(std::atan2(q.y(), q.x()) - reference);
    lo = std::min(lo, azimuths[i]);
  }
  std::vector<double> column_top;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto b = std::size_t((azimuths[i] - lo) / pixel_angle_rad);
    if (b >= column_top.size()) column_top.resize(b + 1, -1.0);
    column_top[b] = std::max(column_top[b], cloud[i].height_m);
  }
  int seen = 0, flat = 0;
  for (double t : column_top) {
    if (t < 0) continue;
    ++seen;
    flat += t >= top_m - tolerance_m;
  }
  bins = seen;
  return seen > 0 ? double(flat) / seen : 0.0;
}

// Whether a nearer object hides the detection's left / right end: in most of its rows the
// processed pixel just beyond its outermost pixel belongs to another object at least
// kOcclusionGapM nearer.
Occlusion occlusion_of(const DepthImage& depth, const std::vector<int>& labels,
                       const Detection& d) {
  constexpr double kOcclusionGapM = 0.3;
  constexpr int kReachPx = 2;  // processed pixels beyond the end (a stereo shadow between)
  Occlusion o;
  if (d.label < 0 || labels.size() != depth.depth_m.size()) return o;
  const int s = depth.scale;
  const int v0 = std::max(0, d.box.v_min / s), v1 = std::min(depth.height(), d.box.v_max / s);
  const int u0 = std::max(0, d.box.u_min / s), u1 = std::min(depth.width(), d.box.u_max / s);
  int rows = 0, left = 0, right = 0;
  const auto nearer = [&](int u, int v, float z, int step) {
    for (int k = 1; k <= kReachPx; ++k) {
      const int uu = u + k * step;
      if (uu < 0 || uu >= depth.width()) return false;
      const std::size_t j = depth.index(uu, v);
      if (labels[j] >= 0 && labels[j] != d.label && depth.depth_m[j] > 0.0f &&
          depth.depth_m[j] < z - kOcclusionGapM)
        return true;
    }
    return false;
  };
  for (int v = v0; v < v1; ++v) {
    int first = -1, last = -1;
    for (int u = u0; u < u1; ++u) {
      if (labels[depth.index(u, v)] != d.label) continue;
      if (first < 0) first = u;
      last = u;
    }
    if (first < 0) continue;
    ++rows;
    left += nearer(first, v, depth.depth_m[depth.index(first, v)], -1);
    right += nearer(last, v, depth.depth_m[depth.index(last, v)], 1);
  }
  o.left = rows > 0 && 2 * left >= rows;
  o.right = rows > 0 && 2 * right >= rows;
  return o;
}

}  // namespace

void validate(const PerceptionParams& p) {
  validate(p.depth);
  require(p.water.stride_px >= 1, "water.stride_px", "must be >= 1");
  require(p.water.inlier_band_m > 0, "water.inlier_band_m", "must be > 0");
  require(p.detector.min_height_m >= 0 && p.detector.min_height_m < p.detector.max_height_m,
          "detector.min_height_m", "must be >= 0 and below max_height_m");
  require(p.detector.min_pixels >= 1, "detector.min_pixels", "must be >= 1");
  validate(p.learned_detector);
  require(p.roi.min_height_m < p.roi.max_height_m, "roi.min_height_m",
          "must be below max_height_m");
  require(p.bearing.coarse_step_rad > 0 && p.bearing.fine_step_rad > 0 &&
              p.bearing.fine_step_rad <= p.bearing.coarse_step_rad,
          "bearing.fine_step_rad", "steps must be > 0 and fine <= coarse");
  require(p.bearing.max_bins >= 1, "bearing.max_bins", "must be >= 1");
  require(p.tracker.gate_chi2 > 0, "tracker.gate_chi2", "must be > 0");
  require(p.tracker.confirm_hits >= 1, "tracker.confirm_hits", "must be >= 1");
  require(p.measurement.position_sigma_floor_m > 0, "measurement.position_sigma_floor_m",
          "must be > 0");
  require(p.min_cluster_points >= 3, "min_cluster_points", "must be >= 3");
}

PerceptionPipeline::PerceptionPipeline(PerceptionParams params)
    : PerceptionPipeline(params, make_detector(params.detector, params.learned_detector),
                         std::make_unique<ProfileFitBearingEstimator>(params.bearing)) {}

PerceptionPipeline::PerceptionPipeline(PerceptionParams params, std::unique_ptr<Detector> detector,
                                       std::unique_ptr<BearingEstimator> bearing)
    : params_(std::move(params)),
      detector_(std::move(detector)),
      bearing_(std::move(bearing)),
      shape_fit_(params_.bearing),
      temporal_(params_.depth.temporal),
      tracker_(params_.tracker) {
  validate(params_);
  if (!detector_ || !bearing_)
    throw std::invalid_argument("perception: detector and bearing needed");
}

void PerceptionPipeline::reset() {
  temporal_.reset();
  tracker_.reset();
}

const DepthImage& PerceptionPipeline::process_depth(const camera::Frame& frame) {
  decimate(frame.depth_mm, frame.depth_scale_m, frame.intrinsics, params_.depth.decimation, depth_);
  spatial_filter(params_.depth.spatial, depth_);
  temporal_.apply(depth_);
  fill_holes(params_.depth.hole_fill, depth_);
  return depth_;
}

const WaterPlaneFit& PerceptionPipeline::fit_water(const camera::Frame& frame) {
  water_ = fit_water_plane_ransac(depth_, water_plane_from_pose(frame.camera_pose), params_.water);
  return water_;
}

const DetectorOutput& PerceptionPipeline::detect(const camera::Frame& frame) {
  detector_->detect({frame, depth_, water_.plane}, detections_);
  return detections_;
}

VesselClass PerceptionPipeline::classify_by_shape(const camera::Frame& frame, const Detection& d,
                                                  const std::vector<CloudPoint>& cloud,
                                                  Occlusion hidden, double& cost) {
  const ShapeClassifierParams& s = params_.shape;
  if (int(cloud.size()) < s.min_points) return VesselClass::kUnknown;
  const Eigen::Vector2d camera = frame.camera_pose.position_ned_m.head<2>();
  const double top = quantile_height(cloud, 0.95);
  if (top < s.min_top_m || top > s.max_top_m) return VesselClass::kUnknown;
  const int edge = depth_.scale;
  const bool low_cut = d.box.u_min <= edge || hidden.left;
  const bool high_cut = d.box.u_max >= frame.width() - edge || hidden.right;
  // Cut off on both sides (a quay between two vessels in front of it): its extent is
  // unknown, so its shape says nothing; a vessel hidden that much is not reported as one.
  if (low_cut && high_cut) return VesselClass::kUnknown;
  const Footprint f = footprint_of(cloud, camera);
  if ((!low_cut && !high_cut && f.width_m < s.min_width_m) || f.length_m > s.max_length_m) {
    return VesselClass::kUnknown;
  }
  int bins = 0;
  const double pixel_angle = 2.0 / depth_.intrinsics.fx_px;  // two processed pixels
  const double flat = flat_top_share(cloud, camera, pixel_angle, top, s.flat_top_tolerance_m, bins);
  if (bins >= s.flat_top_min_bins && flat >= s.max_flat_top_share &&
      f.width_m > s.flat_top_min_width_m) {
    return VesselClass::kUnknown;
  }
  VesselClass best = VesselClass::kUnknown;
  double best_cost = std::numeric_limits<double>::infinity();
  for (VesselClass c : {VesselClass::kTugboat, VesselClass::kOffshoreVessel}) {
    const VesselClassInfo& info = params_.classes[c];
    const BearingInput in{cloud,   camera,  c, &info, 1.0 / depth_.intrinsics.fx_px,
                          low_cut, high_cut};
    const BearingEstimate b = shape_fit_.estimate(in);
    if (!b.valid) continue;
    const double z = (top - info.top_of_freeboard * info.freeboard_m) / s.top_sigma_m;
    if (b.cost + z * z < best_cost) {
      best_cost = b.cost + z * z;
      best = c;
    }
  }
  cost = best_cost;
  return best_cost <= s.max_fit_cost ? best : VesselClass::kUnknown;
}

ObjectEstimate PerceptionPipeline::estimate_one(const camera::Frame& frame, const Detection& d,
                                                std::vector<CloudPoint>& cloud) {
  const camera::CameraPose& pose = frame.camera_pose;
  extract_roi_cloud(depth_, d.box, detections_.labels, d.label, water_.plane, pose, params_.roi,
                    cloud);
  filter_object_cloud(cloud, pose.position_ned_m, params_.cloud);
  return estimate_cloud(frame, d, cloud, occlusion_of(depth_, detections_.labels, d));
}

ObjectEstimate PerceptionPipeline::estimate_cloud(const camera::Frame& frame, const Detection& d,
                                                  std::vector<CloudPoint>& cloud,
                                                  Occlusion hidden) {
  ObjectEstimate e;
  e.detection = d;
  const camera::CameraPose& pose = frame.camera_pose;
  e.vessel_class = params_.shape.enabled ? classify_by_shape(frame, d, cloud, hidden, e.shape_cost)
                                         : d.vessel_class;
  e.detection.vessel_class = e.vessel_class;
  const bool known = e.vessel_class != VesselClass::kUnknown;
  const VesselClassInfo* vessel = known ? &params_.classes[e.vessel_class] : nullptr;
  // An unknown object (quay, buoy) has no size to cluster by: the detection is the cluster.
  if (known) median_cluster(cloud, pose.position_ned_m, *vessel, params_.cluster);
  e.points = int(cloud.size());
  if (e.points < params_.min_cluster_points) return e;
  const int edge = depth_.scale;  // the box touches the image side within one processed pixel
  BearingInput in{cloud,
                  pose.position_ned_m.head<2>(),
                  e.vessel_class,
                  vessel,
                  1.0 / depth_.intrinsics.fx_px,
                  d.box.u_min <= edge,
                  d.box.u_max >= frame.width() - edge};
  const BearingEstimate b = bearing_->estimate(in);
  if (!b.valid) {
    e.points = 0;
    return e;
  }
  e.position_ne_m = b.centre_ne_m;
  e.heading_rad = b.heading_rad;
  e.flip_margin = b.flip_margin;
  e.length_m = b.length_m;
  e.beam_m = b.beam_m;
  e.height_m = high_quantile_height(cloud);
  e.range_m = (b.centre_ne_m - pose.position_ned_m.head<2>()).norm();
  e.truncated = in.low_azimuth_truncated || in.high_azimuth_truncated;
  const MeasurementNoiseParams& m = params_.measurement;
  const double sigma =
      m.position_sigma_floor_m + m.position_sigma_per_range2 * e.range_m * e.range_m;
  e.position_covariance_m2 = Eigen::Matrix2d::Identity() * sigma * sigma;
  return e;
}

namespace {

// Whether p lies inside the footprint of vessel estimate e (its class's length and beam
// about its centre and heading) grown by pad_m.
bool inside_footprint(const ObjectEstimate& e, const Eigen::Vector2d& p, double pad_m) {
  const Eigen::Vector2d d = p - e.position_ne_m;
  const double c = std::cos(e.heading_rad), s = std::sin(e.heading_rad);
  const double along = c * d.x() + s * d.y(), across = -s * d.x() + c * d.y();
  return std::abs(along) <= e.length_m / 2 + pad_m && std::abs(across) <= e.beam_m / 2 + pad_m;
}

// A vessel broken into two detections (a wave hiding its waterline amidships) gives a
// second, smaller vessel report inside the first's footprint: that one is demoted to an
// obstacle of unknown class (it is still there for the planner, it is not a vessel).
void suppress_fragments(std::vector<ObjectEstimate>& estimates, double pad_m) {
  std::vector<std::size_t> order(estimates.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return estimates[a].points > estimates[b].points;
  });
  for (std::size_t k = 0; k < order.size(); ++k) {
    ObjectEstimate& small = estimates[order[k]];
    if (small.vessel_class == VesselClass::kUnknown) continue;
    for (std::size_t j = 0; j < k; ++j) {
      const ObjectEstimate& big = estimates[order[j]];
      if (big.vessel_class != VesselClass::kUnknown &&
          inside_footprint(big, small.position_ne_m, pad_m)) {
        small.vessel_class = VesselClass::kUnknown;
        small.detection.vessel_class = VesselClass::kUnknown;
        break;
      }
    }
  }
}

}  // namespace

namespace {

struct Part {
  std::vector<CloudPoint> cloud;
  ImageBox box;
  double range_m = 0.0;
};

// The full-resolution image box of points seen from the frame's camera.
ImageBox image_box_of(const std::vector<CloudPoint>& points, const camera::Frame& frame) {
  double u0 = frame.width(), v0 = frame.height(), u1 = 0.0, v1 = 0.0;
  for (const CloudPoint& p : points) {
    const Eigen::Vector3d o = frame.camera_pose.to_optical(p.ned_m);
    if (!(o.z() > 0.0)) continue;
    const Eigen::Vector2d uv = camera::project(frame.intrinsics, o);
    u0 = std::min(u0, uv.x());
    v0 = std::min(v0, uv.y());
    u1 = std::max(u1, uv.x());
    v1 = std::max(v1, uv.y());
  }
  ImageBox b;
  b.u_min = std::clamp(int(std::floor(u0)), 0, frame.width());
  b.v_min = std::clamp(int(std::floor(v0)), 0, frame.height());
  b.u_max = std::clamp(int(std::ceil(u1)) + 1, 0, frame.width());
  b.v_max = std::clamp(int(std::ceil(v1)) + 1, 0, frame.height());
  return b;
}

// A part's end is hidden where a nearer part reaches within `reach_px` of it, or where
// it is the whole object's end and that was hidden.
Occlusion occlusion_among(const std::vector<Part>& parts, std::size_t i, const ImageBox& whole,
                          Occlusion whole_hidden, int reach_px) {
  const Part& p = parts[i];
  Occlusion o;
  o.left = whole_hidden.left && p.box.u_min <= whole.u_min + reach_px;
  o.right = whole_hidden.right && p.box.u_max >= whole.u_max - reach_px;
  for (std::size_t j = 0; j < parts.size(); ++j) {
    const Part& q = parts[j];
    if (j == i || q.range_m >= p.range_m) continue;
    o.left = o.left || (q.box.u_min < p.box.u_min && q.box.u_max >= p.box.u_min - reach_px);
    o.right = o.right || (q.box.u_max > p.box.u_max && q.box.u_min <= p.box.u_max + reach_px);
  }
  return o;
}

}  // namespace

std::vector<ObjectEstimate> PerceptionPipeline::split_rejected(const camera::Frame& frame,
                                                               const Detection& d) {
  // One tolerance: finer ones (tried: 0.5 and 0.25 of it) split quay walls into tug-sized
  // pieces (hard world: 23 -> 34 false vessels for +0.5 % recall).
  const Eigen::Vector3d camera = frame.camera_pose.position_ned_m;
  // From the unthinned cloud: thinned to max_points for the whole, a hull in front of a
  // long quay keeps too few points to be classed.
  std::vector<CloudPoint> raw;
  extract_roi_cloud(depth_, d.box, detections_.labels, d.label, water_.plane, frame.camera_pose,
                    params_.roi, raw);
  std::vector<Part> parts;
  for (auto& c : euclidean_clusters(raw, camera, params_.cloud, params_.shape.min_points)) {
    filter_object_cloud(c, camera, params_.cloud);
    if (int(c.size()) < params_.shape.min_points) continue;
    Part& p = parts.emplace_back();
    p.box = image_box_of(c, frame);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const CloudPoint& q : c) mean += q.ned_m;
    p.range_m = (mean / double(c.size()) - camera).head<2>().norm();
    p.cloud = std::move(c);
  }
  if (parts.size() < 2) return {};
  const Occlusion whole_hidden = occlusion_of(depth_, detections_.labels, d);
  std::vector<ObjectEstimate> out;
  bool any_vessel = false;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    Detection part = d;
    part.box = parts[i].box;
    part.label = -1;  // the mask's label is the whole object's
    part.pixel_count = int(parts[i].cloud.size());
    const Occlusion hidden = occlusion_among(parts, i, d.box, whole_hidden, 2 * depth_.scale);
    ObjectEstimate e = estimate_cloud(frame, part, parts[i].cloud, hidden);
    if (e.points < params_.min_cluster_points) continue;
    any_vessel = any_vessel || e.vessel_class != VesselClass::kUnknown;
    out.push_back(e);
  }
  if (!any_vessel) return {};
  return out;
}

const std::vector<ObjectEstimate>& PerceptionPipeline::estimate_objects(
    const camera::Frame& frame) {
  estimates_.clear();
  clouds_.resize(detections_.detections.size());
  for (std::size_t i = 0; i < detections_.detections.size(); ++i) {
    const Detection& d = detections_.detections[i];
    ObjectEstimate e = estimate_one(frame, d, clouds_[i]);
    if (e.vessel_class == VesselClass::kUnknown && params_.shape.split_rejected &&
        params_.shape.enabled) {
      std::vector<ObjectEstimate> parts = split_rejected(frame, d);
      if (!parts.empty()) {
        estimates_.insert(estimates_.end(), parts.begin(), parts.end());
        continue;
      }
    }
    if (e.points >= params_.min_cluster_points) estimates_.push_back(e);
  }
  if (params_.shape.enabled) suppress_fragments(estimates_, params_.shape.fragment_pad_m);
  return estimates_;
}

namespace {

// Whether a vessel centred at p (on the water) projects into the image within the depth
// range: outside, a missing detection says nothing about it.
bool in_view(const camera::Frame& frame, const Eigen::Vector2d& p, double max_depth_m) {
  constexpr double kEdgeShare = 0.05;  // of the width: centres this near the side count as out
  const Eigen::Vector3d q = frame.camera_pose.to_optical({p.x(), p.y(), 0.0});
  if (q.z() < 0.3 || q.z() > max_depth_m) return false;
  const auto& k = frame.intrinsics;
  const double u = k.fx_px * q.x() / q.z() + k.cx_px;
  const double edge = kEdgeShare * k.width_px;
  return u >= edge && u <= k.width_px - edge;
}

}  // namespace

const std::vector<Track>& PerceptionPipeline::track(const camera::Frame& frame) {
  measurements_.clear();
  for (const ObjectEstimate& e : estimates_) {
    measurements_.push_back({e.position_ne_m, e.position_covariance_m2, e.heading_rad,
                             e.flip_margin, e.vessel_class, e.length_m, e.beam_m, e.height_m,
                             e.truncated});
  }
  const double max_depth_m = params_.depth.decimation.max_depth_m;
  const MultiObjectTracker::Observable observable = [&](const Eigen::Vector2d& p) {
    return in_view(frame, p, max_depth_m);
  };
  tracker_.update(frame.stamp_ns, measurements_, observable);
  return tracker_.tracks();
}

const std::vector<ObjectEstimate>& PerceptionPipeline::observe(const camera::Frame& frame) {
  process_depth(frame);
  fit_water(frame);
  detect(frame);
  return estimate_objects(frame);
}

const std::vector<Track>& PerceptionPipeline::step(const camera::Frame& frame) {
  observe(frame);
  return track(frame);
}

void PerceptionPipeline::bev_of(std::size_t i, BevImage& out, const BevParams& params) const {
  const std::vector<CloudPoint> none;
  const auto& cloud = i < clouds_.size() ? clouds_[i] : none;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const CloudPoint& p : cloud) centre += p.ned_m.head<2>();
  if (!cloud.empty()) centre /= double(cloud.size());
  make_bev_image(cloud, centre, params, out);
}

}  // namespace helmsman::perception
