#include "helmsman/perception/cloud_stages.hpp"

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>

namespace helmsman::perception {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Cloud::Ptr water_candidates(const DepthImage& depth, const WaterPlane& prior,
                            const WaterPlaneParams& p) {
  auto cloud = std::make_shared<Cloud>();
  const camera::PinholeIntrinsics& k = depth.intrinsics;
  const double slack = std::tan(p.max_tilt_rad);
  for (int v = 0; v < depth.height(); v += p.stride_px) {
    for (int u = 0; u < depth.width(); u += p.stride_px) {
      const double z = depth.depth_m[depth.index(u, v)];
      if (!(z > 0.0) || z > p.max_range_m) continue;  // also skips NaN
      const Eigen::Vector3d pt = camera::backproject(k, u + 0.5, v + 0.5, z);
      if (std::abs(prior.height_of(pt)) > p.inlier_band_m + slack * pt.norm()) continue;
      cloud->push_back(pcl::PointXYZ(float(pt.x()), float(pt.y()), float(pt.z())));
    }
  }
  return cloud;
}

}  // namespace

WaterPlaneFit fit_water_plane_ransac(const DepthImage& depth, const WaterPlane& prior,
                                     const WaterPlaneParams& p) {
  WaterPlaneFit fit{prior, 0, false};
  if (!p.refine) return fit;
  const Cloud::Ptr cloud = water_candidates(depth, prior, p);
  if (int(cloud->size()) < p.min_inliers) return fit;
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setOptimizeCoefficients(true);
  sac.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setAxis(prior.up_optical.cast<float>());
  sac.setEpsAngle(p.max_tilt_rad);
  sac.setDistanceThreshold(p.ransac_distance_m);
  sac.setMaxIterations(p.ransac_iterations);
  sac.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  sac.segment(inliers, coefficients);
  fit.inliers = int(inliers.indices.size());
  if (fit.inliers < p.min_inliers || coefficients.values.size() != 4) return fit;
  // n.x + d = 0 with n pointing either way; up is the side of the camera (the origin).
  Eigen::Vector3d n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  double d = coefficients.values[3];
  const double norm = n.norm();
  if (!(norm > 0.0)) return fit;
  n /= norm;
  d /= norm;
  if (n.dot(prior.up_optical) < 0) {
    n = -n;
    d = -d;
  }
  WaterPlane plane{n, d};  // height_of(origin) = d: the camera's height above the water
  const double tilt = std::acos(std::clamp(n.dot(prior.up_optical), -1.0, 1.0));
  if (tilt > p.max_tilt_rad || plane.camera_height_m <= 0.0 ||
      std::abs(plane.camera_height_m - prior.camera_height_m) > p.max_height_change_m) {
    return fit;
  }
  fit.plane = plane;
  fit.refined = true;
  return fit;
}

namespace {

// Relative to the first point: float precision far from the origin.
std::shared_ptr<Cloud> to_pcl(const std::vector<CloudPoint>& points) {
  auto cloud = std::make_shared<Cloud>();
  cloud->reserve(points.size());
  const Eigen::Vector3d origin = points.front().ned_m;
  for (const CloudPoint& q : points) {
    const Eigen::Vector3f r = (q.ned_m - origin).cast<float>();
    cloud->push_back(pcl::PointXYZ(r.x(), r.y(), r.z()));
  }
  return cloud;
}

double tolerance_at(const CloudFilterParams& p, double range_m) {
  return p.cluster_tolerance_m + p.cluster_tolerance_per_range2 * range_m * range_m;
}

// Sorted largest first.
std::vector<pcl::PointIndices> extract_clusters(
    const std::shared_ptr<Cloud>& cloud,
    const std::shared_ptr<pcl::search::KdTree<pcl::PointXYZ>>& tree, const std::vector<int>& subset,
    double tolerance_m, int min_points) {
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(tolerance_m);
  ec.setMinClusterSize(min_points);
  ec.setSearchMethod(tree);
  ec.setInputCloud(cloud);
  ec.setIndices(std::make_shared<pcl::Indices>(subset));
  std::vector<pcl::PointIndices> clusters;
  ec.extract(clusters);
  return clusters;
}

}  // namespace

void filter_object_cloud(std::vector<CloudPoint>& points, const Eigen::Vector3d& camera_ned_m,
                         const CloudFilterParams& p) {
  if (points.size() < std::size_t(p.outlier_mean_k) + 1) return;
  if (int(points.size()) > p.max_points) {  // evenly thinned: the shape survives
    const std::size_t step =
        (points.size() + std::size_t(p.max_points) - 1) / std::size_t(p.max_points);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < points.size(); i += step) points[kept++] = points[i];
    points.resize(kept);
  }
  auto cloud = to_pcl(points);
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(cloud);
  std::vector<int> kept_index;
  if (p.outlier_removal) {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
    sor.setInputCloud(cloud);
    sor.setMeanK(p.outlier_mean_k);
    sor.setStddevMulThresh(p.outlier_stddev_mul);
    sor.filter(kept_index);
  } else {
    kept_index.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) kept_index[i] = int(i);
  }
  if (p.euclidean_clustering && kept_index.size() > 1) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int i : kept_index) mean += points[std::size_t(i)].ned_m;
    const double range = (mean / double(kept_index.size()) - camera_ned_m).head<2>().norm();
    const std::vector<pcl::PointIndices> clusters =
        extract_clusters(cloud, tree, kept_index, tolerance_at(p, range), 1);
    if (!clusters.empty()) kept_index = clusters.front().indices;
  }
  std::sort(kept_index.begin(), kept_index.end());
  std::vector<CloudPoint> out;
  out.reserve(kept_index.size());
  for (int i : kept_index) out.push_back(points[std::size_t(i)]);
  points.swap(out);
}

std::vector<std::vector<CloudPoint>> euclidean_clusters(const std::vector<CloudPoint>& points,
                                                        const Eigen::Vector3d& camera_ned_m,
                                                        const CloudFilterParams& params,
                                                        int min_points) {
  std::vector<std::vector<CloudPoint>> out;
  if (points.size() < 2 || min_points < 1) return out;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const CloudPoint& q : points) mean += q.ned_m;
  const double range = (mean / double(points.size()) - camera_ned_m).head<2>().norm();
  auto cloud = to_pcl(points);
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(cloud);
  std::vector<int> all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  for (const pcl::PointIndices& c :
       extract_clusters(cloud, tree, all, tolerance_at(params, range), min_points)) {
    std::vector<int> index = c.indices;
    std::sort(index.begin(), index.end());
    std::vector<CloudPoint>& cluster = out.emplace_back();
    cluster.reserve(index.size());
    for (int i : index) cluster.push_back(points[std::size_t(i)]);
  }
  return out;
}

}  // namespace helmsman::perception
