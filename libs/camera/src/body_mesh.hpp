#pragma once
// Bodies as small sets of convex planar faces in the world frame: a hull prism (outline
// with a rounded or pointed bow, extruded from the waterline to the deck) plus boxes for
// the superstructure. Every part is a convex solid, so back-face culling is exact per part
// and the z-buffer resolves the rest.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "helmsman/camera/scene.hpp"

namespace helmsman::camera::detail {

// Enough for the hull top (11 vertices) plus the one a near-plane clip can add.
inline constexpr int kMaxPolygonVertices = 16;

struct Polygon3 {
  std::array<Eigen::Vector3d, kMaxPolygonVertices> vertex;
  int count = 0;
};

struct MeshFace {
  Polygon3 polygon;                // convex, planar, world frame (NED), m
  Eigen::Vector3d outward_normal;  // unit, world frame
  Rgb8 colour;                     // unshaded surface colour
};

struct BoundingSphere {
  Eigen::Vector3d centre_ned_m;
  double radius_m = 0.0;
};

// Appends the world-frame faces of body to faces (bottom faces on the water are left out:
// the camera is always above the water and cannot see them).
void append_body_faces(const Body& body, std::vector<MeshFace>& faces);

BoundingSphere bounding_sphere(const Body& body);

}  // namespace helmsman::camera::detail
