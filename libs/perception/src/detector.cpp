#include "helmsman/perception/detector.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace helmsman::perception {
namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[std::size_t(i)] != i) {
    parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];  // path halving
    i = parent[std::size_t(i)];
  }
  return i;
}

void unite(std::vector<int>& parent, int a, int b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a != b) parent[std::size_t(std::max(a, b))] = std::min(a, b);
}

// Height above the water of every processed pixel; NaN where there is no depth.
void compute_heights(const DepthImage& depth, const WaterPlane& water, std::vector<float>& h) {
  const camera::PinholeIntrinsics& k = depth.intrinsics;
  h.assign(depth.depth_m.size(), std::numeric_limits<float>::quiet_NaN());
  std::vector<double> column_term(std::size_t(depth.width()));
  for (int u = 0; u < depth.width(); ++u) {
    column_term[std::size_t(u)] = water.up_optical.x() * (u + 0.5 - k.cx_px) / k.fx_px;
  }
  for (int v = 0; v < depth.height(); ++v) {
    const double row_term =
        water.up_optical.y() * (v + 0.5 - k.cy_px) / k.fy_px + water.up_optical.z();
    for (int u = 0; u < depth.width(); ++u) {
      const std::size_t i = depth.index(u, v);
      const double z = depth.depth_m[i];
      if (z > 0.0)
        h[i] = float(water.camera_height_m + z * (column_term[std::size_t(u)] + row_term));
    }
  }
}

struct ComponentStats {
  int u_min = std::numeric_limits<int>::max(), v_min = std::numeric_limits<int>::max();
  int u_max = -1, v_max = -1;
  int pixels = 0;
  float peak_height_m = 0.0f;
  std::array<int, 3> colour_votes{};  // per VesselClass value, count
  int colour_samples = 0;
  // Bird's-eye bounds of the component's points, NED north/east, m.
  double north_min = std::numeric_limits<double>::infinity(), north_max = -north_min;
  double east_min = north_min, east_max = -north_min;

  void add_point(const Eigen::Vector3d& ned) {
    north_min = std::min(north_min, ned.x());
    north_max = std::max(north_max, ned.x());
    east_min = std::min(east_min, ned.y());
    east_max = std::max(east_max, ned.y());
  }
  void absorb(const ComponentStats& o) {
    u_min = std::min(u_min, o.u_min);
    v_min = std::min(v_min, o.v_min);
    u_max = std::max(u_max, o.u_max);
    v_max = std::max(v_max, o.v_max);
    pixels += o.pixels;
    peak_height_m = std::max(peak_height_m, o.peak_height_m);
    for (std::size_t k = 0; k < colour_votes.size(); ++k) colour_votes[k] += o.colour_votes[k];
    colour_samples += o.colour_samples;
    north_min = std::min(north_min, o.north_min);
    north_max = std::max(north_max, o.north_max);
    east_min = std::min(east_min, o.east_min);
    east_max = std::max(east_max, o.east_max);
  }
};

// A deck or a sloping face seen at a grazing angle jumps in depth from row to row, so one
// vessel can fall into several components: join those whose image boxes touch and whose
// bird's-eye bounds overlap (with a gap allowance).
bool bev_within(const ComponentStats& a, const ComponentStats& b, double gap_m) {
  return a.north_min <= b.north_max + gap_m && b.north_min <= a.north_max + gap_m &&
         a.east_min <= b.east_max + gap_m && b.east_min <= a.east_max + gap_m;
}

bool same_object(const ComponentStats& a, const ComponentStats& b,
                 const AboveWaterDetectorParams& p) {
  const bool image_touch = a.u_min <= b.u_max + 1 && b.u_min <= a.u_max + 1 &&
                           a.v_min <= b.v_max + 1 && b.v_min <= a.v_max + 1;
  if (!image_touch) return false;
  if (bev_within(a, b, p.merge_gap_m)) return true;
  // A superstructure standing behind a hull face (the deck between too flat to be seen):
  // the same columns, one on top of the other, up to a hull length apart.
  const int overlap = std::min(a.u_max, b.u_max) - std::max(a.u_min, b.u_min) + 1;
  const int narrower = std::min(a.u_max - a.u_min, b.u_max - b.u_min) + 1;
  return overlap >= p.stacked_min_column_overlap * narrower &&
         bev_within(a, b, p.stacked_merge_gap_m);
}

// Merges components into their partners; returns for each component the one it joined.
std::vector<int> merge_components(std::vector<ComponentStats>& stats,
                                  const AboveWaterDetectorParams& params) {
  std::vector<int> into(stats.size());
  for (std::size_t i = 0; i < stats.size(); ++i) into[i] = int(i);
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < stats.size(); ++i) {
      if (into[i] != int(i)) continue;
      for (std::size_t j = i + 1; j < stats.size(); ++j) {
        if (into[j] != int(j) || !same_object(stats[i], stats[j], params)) continue;
        stats[i].absorb(stats[j]);
        into[j] = int(i);
        merged = true;
      }
    }
  }
  for (std::size_t i = 0; i < stats.size(); ++i) {
    while (into[std::size_t(into[i])] != into[i]) into[i] = into[std::size_t(into[i])];
  }
  return into;
}

// One vote per hull-band pixel: a pixel on the silhouette's edge often shows water or sky,
// which would drag a mean colour away from every class; a vote just goes to no class.
void add_colour(const camera::Frame& frame, int u_full, int v_full, const ClassTable& classes,
                const ColourClassifierParams& params, ComponentStats& s) {
  const std::uint8_t* px = &frame.rgb[3 * frame.index(u_full, v_full)];
  const double sum = double(px[0]) + px[1] + px[2];
  ++s.colour_samples;
  if (sum < 30.0) return;  // too dark for a stable chromaticity
  ++s.colour_votes[std::size_t(classify_by_colour(px[0] / sum, px[1] / sum, classes, params))];
}

VesselClass decide_class(const ComponentStats& s, double min_fraction) {
  const auto& v = s.colour_votes;
  const auto tug = std::size_t(VesselClass::kTugboat);
  const auto osv = std::size_t(VesselClass::kOffshoreVessel);
  const VesselClass c = v[tug] >= v[osv] ? VesselClass::kTugboat : VesselClass::kOffshoreVessel;
  const int votes = v[std::size_t(c)];
  return votes > 0 && votes >= min_fraction * s.colour_samples ? c : VesselClass::kUnknown;
}

// Labels every standing pixel with its component, gathers per-component statistics.
std::vector<ComponentStats> label_components(const DetectorInput& in, const std::vector<float>& h,
                                             std::vector<int>& parent,
                                             const AboveWaterDetectorParams& params,
                                             std::vector<int>& labels) {
  const double hull_band_m = params.colour.hull_band_max_height_m;
  const DepthImage& depth = in.depth;
  const int s = depth.scale;
  std::vector<ComponentStats> stats;
  labels.assign(depth.depth_m.size(), -1);
  for (int v = 0; v < depth.height(); ++v) {
    for (int u = 0; u < depth.width(); ++u) {
      const std::size_t i = depth.index(u, v);
      if (parent[i] < 0) continue;
      // The root is the smallest index of its set, so it was labelled first.
      const int root = find_root(parent, int(i));
      if (labels[std::size_t(root)] < 0) {
        labels[std::size_t(root)] = int(stats.size());
        stats.emplace_back();
      }
      labels[i] = labels[std::size_t(root)];
      ComponentStats& c = stats[std::size_t(labels[i])];
      c.u_min = std::min(c.u_min, u);
      c.u_max = std::max(c.u_max, u);
      c.v_min = std::min(c.v_min, v);
      c.v_max = std::max(c.v_max, v);
      ++c.pixels;
      c.peak_height_m = std::max(c.peak_height_m, h[i]);
      const Eigen::Vector3d p =
          camera::backproject(depth.intrinsics, u + 0.5, v + 0.5, depth.depth_m[i]);
      c.add_point(in.frame.camera_pose.to_world(p));
      if (h[i] < hull_band_m) {
        add_colour(in.frame, u * s + s / 2, v * s + s / 2, params.classes, params.colour, c);
      }
    }
  }
  return stats;
}

}  // namespace

VesselClass classify_by_colour(double chroma_r, double chroma_g, const ClassTable& classes,
                               const ColourClassifierParams& params) {
  // Hue about the grey point: haze and shade mix grey in, which lowers the saturation
  // but keeps the hue.
  constexpr double kGrey = 1.0 / 3.0;
  if (std::hypot(chroma_r - kGrey, chroma_g - kGrey) < params.min_saturation) {
    return VesselClass::kUnknown;
  }
  const double hue = std::atan2(chroma_g - kGrey, chroma_r - kGrey);
  VesselClass best = VesselClass::kUnknown;
  double best_difference = params.max_hue_difference_rad;
  for (VesselClass c : {VesselClass::kTugboat, VesselClass::kOffshoreVessel}) {
    const auto& rgb = classes[c].hull_rgb;
    const double sum = double(rgb[0]) + rgb[1] + rgb[2];
    const double class_hue = std::atan2(rgb[1] / sum - kGrey, rgb[0] / sum - kGrey);
    const double difference = std::abs(wrap_angle(hue - class_hue));
    if (difference < best_difference) {
      best_difference = difference;
      best = c;
    }
  }
  return best;
}

AboveWaterDetector::AboveWaterDetector(AboveWaterDetectorParams params) : params_(params) {}

void AboveWaterDetector::detect(const DetectorInput& in, DetectorOutput& out) {
  const DepthImage& depth = in.depth;
  const int w = depth.width(), h = depth.height();
  compute_heights(depth, in.water, height_m_);
  const auto standing = [&](std::size_t i) {
    const float hi = height_m_[i];
    return hi > params_.min_height_m && hi < params_.max_height_m;  // false for NaN
  };
  const auto linked = [&](std::size_t a, std::size_t b) {
    const float za = depth.depth_m[a], zb = depth.depth_m[b], jump = std::abs(za - zb);
    if (jump < params_.link_delta_m + params_.link_delta_per_range2 * za * za) return true;
    // A deck seen at a grazing angle jumps in depth from row to row but not in height.
    return jump < params_.flat_link_max_jump_m &&
           std::abs(height_m_[a] - height_m_[b]) < params_.flat_link_height_m;
  };
  // The standing mask, opened with a horizontal 3 x 1 element (OpenCV): a wave crest or a
  // stray stereo match one or two pixels wide is not an object; a hull is wider than
  // three processed pixels even at 15 m, and a one-row structure survives.
  cv::Mat mask(h, w, CV_8U);
  for (int v = 0; v < h; ++v) {
    auto* row = mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < w; ++u) row[u] = standing(depth.index(u, v)) ? 255 : 0;
  }
  if (params_.open_width_px > 1) {
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_RECT, {params_.open_width_px, 1}));
  }
  parent_.resize(depth.depth_m.size());
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = depth.index(u, v);
      parent_[i] = mask.at<std::uint8_t>(v, u) != 0 ? int(i) : -1;
      if (parent_[i] < 0) continue;
      // Earlier neighbours: left, up-left, up, up-right.
      const int du[] = {-1, -1, 0, 1}, dv[] = {0, -1, -1, -1};
      for (int n = 0; n < 4; ++n) {
        const int nu = u + du[n], nv = v + dv[n];
        if (nu < 0 || nu >= w || nv < 0) continue;
        const std::size_t j = depth.index(nu, nv);
        if (parent_[j] >= 0 && linked(i, j)) unite(parent_, int(i), int(j));
      }
    }
  }
  std::vector<ComponentStats> stats = label_components(in, height_m_, parent_, params_, out.labels);
  const std::vector<int> into = merge_components(stats, params_);
  // Keep the plausible components; renumber the label image to detection indices.
  std::vector<int> detection_of(stats.size(), -1);
  out.detections.clear();
  const int s = depth.scale;
  for (std::size_t c = 0; c < stats.size(); ++c) {
    const ComponentStats& st = stats[c];
    if (into[c] != int(c)) continue;
    if (st.pixels < params_.min_pixels || st.peak_height_m < params_.min_peak_height_m) continue;
    Detection d;
    d.box = {st.u_min * s, st.v_min * s, (st.u_max + 1) * s, (st.v_max + 1) * s};
    d.label = int(out.detections.size());
    d.pixel_count = st.pixels;
    d.vessel_class = decide_class(st, params_.colour.min_vote_fraction);
    // More pixels and a taller object: more certainly something on the water.
    d.score = std::min(1.0, st.pixels / 50.0) * std::min(1.0, st.peak_height_m / 0.1);
    detection_of[c] = d.label;
    out.detections.push_back(d);
  }
  for (int& l : out.labels) {
    if (l >= 0) l = detection_of[std::size_t(into[std::size_t(l)])];
  }
}

}  // namespace helmsman::perception
