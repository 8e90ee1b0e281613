#pragma once
// Z-buffered scanline fill of convex planar polygons. The buffer holds inverse depth
// (1/z), which is affine in pixel coordinates for a plane, so every covered pixel gets its
// exact perspective-correct depth from three coefficients and one multiply-add.

#include <Eigen/Core>
#include <cstdint>

#include "body_mesh.hpp"
#include "helmsman/camera/intrinsics.hpp"

namespace helmsman::camera::detail {

struct InverseDepthTarget {
  int width = 0, height = 0;
  float* inverse_depth = nullptr;        // 1/z per pixel, 1/m; 0 = nothing drawn
  std::uint32_t* face = nullptr;         // index of the nearest face per pixel
  std::uint8_t* row_has_face = nullptr;  // per row: set to 1 once anything is drawn on it
};

// Draws a convex polygon given in the optical frame (x right, y down, z forward) whose
// outward unit normal is normal_optical. Back faces and parts nearer than near_m are not
// drawn. Returns false if nothing of it could be visible.
bool rasterise_face(const Polygon3& polygon_optical, const Eigen::Vector3d& normal_optical,
                    const PinholeIntrinsics& k, double near_m, std::uint32_t face_index,
                    InverseDepthTarget& target);

}  // namespace helmsman::camera::detail
