#pragma once
// The water surface as a plane in the optical frame. The prior comes from the camera
// pose (water at NED z = 0); the refinement fits a plane to the depth points near the
// prior, which absorbs heave, pitch and roll the pose does not know about.

#include <Eigen/Core>

#include "helmsman/camera/frame.hpp"
#include "helmsman/perception/depth_processing.hpp"

namespace helmsman::perception {

struct WaterPlane {
  Eigen::Vector3d up_optical{0.0, -1.0, 0.0};  // unit normal pointing up, optical frame
  double camera_height_m = 0.2;                // height of the optical centre above the water, m

  // Height above the water of an optical-frame point, m.
  double height_of(const Eigen::Vector3d& p_optical) const {
    return camera_height_m + up_optical.dot(p_optical);
  }
};

// The plane NED z = 0 seen from the camera pose.
WaterPlane water_plane_from_pose(const camera::CameraPose& pose);

struct WaterPlaneParams {
  bool refine = true;
  double inlier_band_m = 0.04;        // points within this of the prior plane fit it, m
  double max_range_m = 12.0;          // farther points are too noisy to help, m
  int stride_px = 3;                  // use every stride-th pixel per axis, pixels
  int min_inliers = 200;              // fewer: keep the prior, count
  double max_tilt_rad = 0.12;         // a fit tilted more than this from the prior is rejected, rad
  double max_height_change_m = 0.08;  // a fit moving the plane more than this is rejected, m
  double ransac_distance_m = 0.02;    // RANSAC inlier distance (fit_water_plane_ransac), m
  int ransac_iterations = 100;        // RANSAC hypotheses, count
};

struct WaterPlaneFit {
  WaterPlane plane;
  int inliers = 0;       // points used, count
  bool refined = false;  // false: the prior was kept
};

// Least-squares plane through the points near the prior (two passes, the second with
// half the band). Falls back to the prior when the fit is weak or implausible.
WaterPlaneFit refine_water_plane(const DepthImage& depth, const WaterPlane& prior,
                                 const WaterPlaneParams& params);

}  // namespace helmsman::perception
