#include "helmsman/perception/point_cloud.hpp"

#include <algorithm>
#include <cmath>

namespace helmsman::perception {
namespace {

double median_in_place(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

ImageBox processed_pixels_of(const DepthImage& depth, const ImageBox& box) {
  const int s = depth.scale;
  return {std::max(0, box.u_min / s), std::max(0, box.v_min / s),
          std::min(depth.width(), (box.u_max + s - 1) / s),
          std::min(depth.height(), (box.v_max + s - 1) / s)};
}

void extract_roi_cloud(const DepthImage& depth, const ImageBox& box, const std::vector<int>& labels,
                       int label, const WaterPlane& water, const camera::CameraPose& pose,
                       const RoiCloudParams& params, std::vector<CloudPoint>& out) {
  out.clear();
  const auto [u0, v0, u1, v1] = processed_pixels_of(depth, box);
  const bool use_labels = label >= 0 && labels.size() == depth.depth_m.size();
  for (int v = v0; v < v1; ++v) {
    for (int u = u0; u < u1; ++u) {
      const std::size_t i = depth.index(u, v);
      const double z = depth.depth_m[i];
      if (!(z > 0.0) || (use_labels && labels[i] != label)) continue;
      const Eigen::Vector3d p = camera::backproject(depth.intrinsics, u + 0.5, v + 0.5, z);
      const double h = water.height_of(p);
      if (h < params.min_height_m || h > params.max_height_m) continue;
      out.push_back({pose.to_world(p), h});
    }
  }
}

Eigen::Vector3d median_cluster(std::vector<CloudPoint>& points, const Eigen::Vector3d& camera_ned_m,
                               const VesselClassInfo& vessel, const MedianClusterParams& p) {
  if (points.empty()) return camera_ned_m;
  std::vector<double> xs, ys, zs;
  xs.reserve(points.size());
  ys.reserve(points.size());
  zs.reserve(points.size());
  for (const CloudPoint& pt : points) {
    xs.push_back(pt.ned_m.x());
    ys.push_back(pt.ned_m.y());
    zs.push_back(pt.ned_m.z());
  }
  const Eigen::Vector3d median(median_in_place(xs), median_in_place(ys), median_in_place(zs));
  const double range = (median - camera_ned_m).head<2>().norm();
  const double radius = 0.5 * p.half_length_weight * vessel.length_m +
                        0.5 * p.half_beam_weight * vessel.beam_m + p.margin_m +
                        p.noise_sigmas * p.noise_per_range2 * range * range;
  const double max_height = p.max_height_of_freeboard * vessel.freeboard_m;
  std::erase_if(points, [&](const CloudPoint& pt) {
    return (pt.ned_m - median).head<2>().squaredNorm() > radius * radius ||
           pt.height_m > max_height;
  });
  return median;
}

}  // namespace helmsman::perception
