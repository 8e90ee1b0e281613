#include "helmsman/perception/water_plane.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace helmsman::perception {
namespace {

struct PlaneSums {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  int count = 0;
};

PlaneSums collect(const DepthImage& depth, const WaterPlane& plane, double band_m,
                  const WaterPlaneParams& p) {
  PlaneSums s;
  const camera::PinholeIntrinsics& k = depth.intrinsics;
  for (int v = 0; v < depth.height(); v += p.stride_px) {
    for (int u = 0; u < depth.width(); u += p.stride_px) {
      const double z = depth.depth_m[depth.index(u, v)];
      if (!(z > 0.0) || z > p.max_range_m) continue;  // also skips NaN
      const Eigen::Vector3d pt = camera::backproject(k, u + 0.5, v + 0.5, z);
      if (std::abs(plane.height_of(pt)) > band_m) continue;
      s.sum += pt;
      s.outer += pt * pt.transpose();
      ++s.count;
    }
  }
  return s;
}

}  // namespace

WaterPlane water_plane_from_pose(const camera::CameraPose& pose) {
  // Up in NED is -z; expressed in the optical frame through the pose's rotation.
  WaterPlane plane;
  plane.up_optical = pose.world_from_optical.transpose() * Eigen::Vector3d(0.0, 0.0, -1.0);
  plane.camera_height_m = -pose.position_ned_m.z();
  return plane;
}

WaterPlaneFit refine_water_plane(const DepthImage& depth, const WaterPlane& prior,
                                 const WaterPlaneParams& p) {
  WaterPlaneFit fit{prior, 0, false};
  if (!p.refine) return fit;
  WaterPlane plane = prior;
  for (double band : {p.inlier_band_m, 0.5 * p.inlier_band_m}) {
    const PlaneSums s = collect(depth, plane, band, p);
    fit.inliers = s.count;
    if (s.count < p.min_inliers) return {prior, s.count, false};
    const Eigen::Vector3d centroid = s.sum / s.count;
    const Eigen::Matrix3d cov = s.outer / s.count - centroid * centroid.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    Eigen::Vector3d up = eig.eigenvectors().col(0);  // smallest spread: the normal
    if (up.dot(prior.up_optical) < 0) up = -up;
    plane.up_optical = up;
    plane.camera_height_m = -up.dot(centroid);
  }
  const double tilt = std::acos(std::clamp(plane.up_optical.dot(prior.up_optical), -1.0, 1.0));
  if (tilt > p.max_tilt_rad ||
      std::abs(plane.camera_height_m - prior.camera_height_m) > p.max_height_change_m) {
    return {prior, fit.inliers, false};
  }
  fit.plane = plane;
  fit.refined = true;
  return fit;
}

}  // namespace helmsman::perception
