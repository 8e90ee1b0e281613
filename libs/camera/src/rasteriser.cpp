#include "rasteriser.hpp"

#include <algorithm>
#include <cmath>

namespace helmsman::camera::detail {
namespace {

// Sutherland-Hodgman against z >= near_m. A convex polygon gains at most one vertex.
Polygon3 clip_near(const Polygon3& in, double near_m) {
  Polygon3 out;
  for (int i = 0; i < in.count; ++i) {
    const Eigen::Vector3d& a = in.vertex[i];
    const Eigen::Vector3d& b = in.vertex[(i + 1) % in.count];
    const bool a_in = a.z() >= near_m, b_in = b.z() >= near_m;
    if (a_in) out.vertex[out.count++] = a;
    if (a_in != b_in && out.count < kMaxPolygonVertices) {
      const double t = (near_m - a.z()) / (b.z() - a.z());
      out.vertex[out.count++] = a + t * (b - a);
    }
  }
  return out;
}

struct ScreenPolygon {
  std::array<Eigen::Vector2f, kMaxPolygonVertices> p;
  int count = 0;
  float y_min = 0, y_max = 0;
};

ScreenPolygon project_polygon(const Polygon3& poly, const PinholeIntrinsics& k) {
  ScreenPolygon s;
  s.count = poly.count;
  s.y_min = 1e30f;
  s.y_max = -1e30f;
  for (int i = 0; i < poly.count; ++i) {
    const Eigen::Vector2d uv = project(k, poly.vertex[i]);
    s.p[i] = uv.cast<float>();
    s.y_min = std::min(s.y_min, s.p[i].y());
    s.y_max = std::max(s.y_max, s.p[i].y());
  }
  return s;
}

// Horizontal extent [left, right) of the polygon on the line y; false if it misses it.
// Each edge is evaluated from its upper end, so faces sharing an edge meet exactly.
bool span_at(const ScreenPolygon& s, float y, float& left, float& right) {
  left = 1e30f;
  right = -1e30f;
  for (int i = 0; i < s.count; ++i) {
    Eigen::Vector2f a = s.p[i], b = s.p[(i + 1) % s.count];
    if (a.y() > b.y()) std::swap(a, b);
    if (!(y >= a.y() && y < b.y())) continue;
    const float x = a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
    left = std::min(left, x);
    right = std::max(right, x);
  }
  return left < right;
}

// First pixel whose centre is at or beyond coordinate c, clamped to [0, limit].
int first_centre_at_or_after(float c, int limit) {
  const float f = std::ceil(c - 0.5f);
  return static_cast<int>(std::clamp(f, 0.0f, static_cast<float>(limit)));
}

struct InverseDepthPlane {
  float du, dv, c;  // 1/z = du * u + dv * v + c at pixel-centre coordinates (u, v)
};

// Plane n.X = d in the optical frame: with X = z * ((u-cx)/fx, (v-cy)/fy, 1),
// 1/z = n.((u-cx)/fx, (v-cy)/fy, 1) / d.
InverseDepthPlane inverse_depth_plane(const Eigen::Vector3d& n, double d,
                                      const PinholeIntrinsics& k) {
  const double du = n.x() / (k.fx_px * d), dv = n.y() / (k.fy_px * d);
  const double c = (n.z() - n.x() * k.cx_px / k.fx_px - n.y() * k.cy_px / k.fy_px) / d;
  return {static_cast<float>(du), static_cast<float>(dv), static_cast<float>(c)};
}

void fill_row(float* inverse_depth, std::uint32_t* face, int i_begin, int i_end, float row_base,
              float du, std::uint32_t face_index) {
  for (int i = i_begin; i < i_end; ++i) {
    const float iz = row_base + du * static_cast<float>(i);
    if (iz > inverse_depth[i]) {
      inverse_depth[i] = iz;
      face[i] = face_index;
    }
  }
}

}  // namespace

bool rasterise_face(const Polygon3& polygon_optical, const Eigen::Vector3d& normal_optical,
                    const PinholeIntrinsics& k, double near_m, std::uint32_t face_index,
                    InverseDepthTarget& target) {
  // The camera (the origin) must be on the outer side: n.(0 - p0) > 0.
  const double d = normal_optical.dot(polygon_optical.vertex[0]);
  if (d > -1e-9) return false;
  const Polygon3 clipped = clip_near(polygon_optical, near_m);
  if (clipped.count < 3) return false;
  const ScreenPolygon s = project_polygon(clipped, k);
  const InverseDepthPlane plane = inverse_depth_plane(normal_optical, d, k);
  const int j_begin = first_centre_at_or_after(s.y_min, target.height);
  const int j_end = first_centre_at_or_after(s.y_max, target.height);
  for (int j = j_begin; j < j_end; ++j) {
    const float y = static_cast<float>(j) + 0.5f;
    float left = 0, right = 0;
    if (!span_at(s, y, left, right)) continue;
    const int i_begin = first_centre_at_or_after(left, target.width);
    const int i_end = first_centre_at_or_after(right, target.width);
    if (i_begin >= i_end) continue;
    target.row_has_face[j] = 1;
    const std::size_t row = static_cast<std::size_t>(j) * static_cast<std::size_t>(target.width);
    const float row_base = plane.du * 0.5f + plane.dv * y + plane.c;
    fill_row(target.inverse_depth + row, target.face + row, i_begin, i_end, row_base, plane.du,
             face_index);
  }
  return true;
}

}  // namespace helmsman::camera::detail
