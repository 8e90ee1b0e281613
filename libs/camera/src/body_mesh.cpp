#include "body_mesh.hpp"

#include <cmath>
#include <numbers>

namespace helmsman::camera::detail {
namespace {

// A box on a vessel, in fractions of the vessel's dimensions so that a scaled vessel keeps
// its proportions.
struct PartShape {
  double centre_x_of_length;  // box centre along body x / L
  double length_of_length;    // box length / L
  double beam_of_beam;        // box beam / B
  double base_of_height;      // box bottom above water / hull height H
  double height_of_height;    // box height / H
  Rgb8 colour;
};

struct ClassShape {
  BodyDimensions dimensions;
  double bow_of_length;  // length of the tapering bow / L
  bool rounded_bow;      // elliptical (tug) or pointed (offshore) bow
  Rgb8 hull;
  Rgb8 deck;
  std::array<PartShape, 3> parts;
  int part_count;
};

// Dimensions and hull paint are config/vessels/classes.yaml's (the one source of truth; a
// test in services/perception checks they agree). Tito Neri (tug, 1:30): 0.97 x 0.30 m;
// wheelhouse amidships, a dark mast on top. Offshore supply vessel (1:30): long hull,
// accommodation and bridge forward, open aft deck, a funnel behind the bridge.
const ClassShape& class_shape(BodyClass body_class) {
  static constexpr ClassShape kTug{{0.97, 0.30, 0.10},
                                   0.28,
                                   true,
                                   {200, 40, 35},
                                   {96, 92, 84},
                                   {{{0.06, 0.24, 0.72, 1.0, 1.10, {232, 224, 200}},
                                     {0.04, 0.06, 0.18, 2.1, 0.70, {48, 48, 50}},
                                     {}}},
                                   2};
  static constexpr ClassShape kOffshore{{1.50, 0.33, 0.12},
                                        0.18,
                                        false,
                                        {30, 60, 140},
                                        {118, 110, 96},
                                        {{{0.24, 0.26, 0.90, 1.0, 1.30, {238, 238, 232}},
                                          {0.28, 0.12, 1.00, 2.3, 0.60, {205, 210, 218}},
                                          {0.14, 0.05, 0.25, 2.3, 0.80, {214, 96, 30}}}},
                                        3};
  static constexpr ClassShape kBox{{2.0, 0.4, 0.3}, 0.0, false, {138, 136, 128},
                                   {150, 148, 140}, {},  0};
  switch (body_class) {
    case BodyClass::kTugboat:
      return kTug;
    case BodyClass::kOffshoreVessel:
      return kOffshore;
    case BodyClass::kStaticBox:
      break;
  }
  return kBox;
}

using Outline = std::array<Eigen::Vector2d, kMaxPolygonVertices>;

// Top-view hull outline in the body frame (x forward, y starboard), convex, in order.
int hull_outline(const ClassShape& shape, const BodyDimensions& d, Outline& out) {
  const double half_l = d.length_m / 2, half_b = d.beam_m / 2;
  const double bow = shape.bow_of_length * d.length_m;
  int n = 0;
  out[n++] = {-half_l, -half_b};
  out[n++] = {-half_l, half_b};
  if (bow <= 0.0) {
    out[n++] = {half_l, half_b};
    out[n++] = {half_l, -half_b};
    return n;
  }
  const double bow_start = half_l - bow;
  constexpr int kSteps = 4;
  // Starboard side forward to the stem, then back down the port side.
  for (int side = 1; side >= -1; side -= 2) {
    for (int s = 0; s <= kSteps; ++s) {
      const int step = side > 0 ? s : kSteps - s;
      if (side < 0 && step == kSteps) continue;  // the stem is already in
      const double t = static_cast<double>(step) / kSteps;
      double x = 0, y = 0;
      if (shape.rounded_bow) {
        const double a = t * std::numbers::pi / 2;
        x = bow_start + bow * std::sin(a);
        y = half_b * std::cos(a);
      } else {
        x = bow_start + bow * t;
        y = half_b * (1 - t * t);
      }
      out[n++] = {x, side * y};
    }
  }
  return n;
}

struct Placement {
  double x, y, cos_psi, sin_psi;
  Eigen::Vector3d to_world(const Eigen::Vector2d& p, double z) const {
    return {x + cos_psi * p.x() - sin_psi * p.y(), y + sin_psi * p.x() + cos_psi * p.y(), z};
  }
  Eigen::Vector3d rotate(const Eigen::Vector3d& v) const {
    return {cos_psi * v.x() - sin_psi * v.y(), sin_psi * v.x() + cos_psi * v.y(), v.z()};
  }
};

// Extrudes a convex outline between z_bottom and z_top (NED z, so z_top < z_bottom).
void extrude(const Outline& outline, int n, double z_bottom, double z_top, bool with_bottom,
             Rgb8 side_colour, Rgb8 top_colour, const Placement& at, std::vector<MeshFace>& faces) {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) centroid += outline[i];
  centroid /= n;
  MeshFace top{{}, at.rotate({0, 0, -1}), top_colour};
  MeshFace bottom{{}, at.rotate({0, 0, 1}), side_colour};
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = outline[i];
    const Eigen::Vector2d& b = outline[(i + 1) % n];
    Eigen::Vector2d normal(b.y() - a.y(), a.x() - b.x());
    if (normal.squaredNorm() < 1e-18) continue;
    normal.normalize();
    if (normal.dot(a - centroid) < 0) normal = -normal;
    MeshFace side{{}, at.rotate({normal.x(), normal.y(), 0}), side_colour};
    side.polygon.vertex[0] = at.to_world(a, z_bottom);
    side.polygon.vertex[1] = at.to_world(b, z_bottom);
    side.polygon.vertex[2] = at.to_world(b, z_top);
    side.polygon.vertex[3] = at.to_world(a, z_top);
    side.polygon.count = 4;
    faces.push_back(side);
    top.polygon.vertex[i] = at.to_world(a, z_top);
    bottom.polygon.vertex[n - 1 - i] = at.to_world(a, z_bottom);
  }
  top.polygon.count = n;
  bottom.polygon.count = n;
  faces.push_back(top);
  if (with_bottom) faces.push_back(bottom);
}

double total_height(const ClassShape& shape, const BodyDimensions& d) {
  double top = 1.0;
  for (int i = 0; i < shape.part_count; ++i) {
    const PartShape& p = shape.parts[i];
    top = std::max(top, p.base_of_height + p.height_of_height);
  }
  return top * d.height_m;
}

}  // namespace

void append_body_faces(const Body& body, std::vector<MeshFace>& faces) {
  const ClassShape& shape = class_shape(body.body_class);
  const BodyDimensions& d = body.dimensions;
  const Placement at{body.x_m, body.y_m, std::cos(body.psi_rad), std::sin(body.psi_rad)};
  const Rgb8 main = body.colour.value_or(shape.hull);
  Outline outline;
  const int n = hull_outline(shape, d, outline);
  extrude(outline, n, 0.0, -d.height_m, false, main, shape.deck, at, faces);
  for (int i = 0; i < shape.part_count; ++i) {
    const PartShape& p = shape.parts[i];
    const double cx = p.centre_x_of_length * d.length_m;
    const double half_l = p.length_of_length * d.length_m / 2;
    const double half_b = p.beam_of_beam * d.beam_m / 2;
    Outline box{};
    box[0] = {cx - half_l, -half_b};
    box[1] = {cx - half_l, half_b};
    box[2] = {cx + half_l, half_b};
    box[3] = {cx + half_l, -half_b};
    const double base = p.base_of_height * d.height_m;
    extrude(box, 4, -base, -(base + p.height_of_height * d.height_m), true, p.colour, p.colour, at,
            faces);
  }
}

BoundingSphere bounding_sphere(const Body& body) {
  const ClassShape& shape = class_shape(body.body_class);
  const BodyDimensions& d = body.dimensions;
  const double h = total_height(shape, d);
  return {{body.x_m, body.y_m, -h / 2},
          0.5 * std::sqrt(d.length_m * d.length_m + d.beam_m * d.beam_m + h * h)};
}

}  // namespace helmsman::camera::detail

namespace helmsman::camera {

BodyDimensions default_dimensions(BodyClass body_class) {
  return detail::class_shape(body_class).dimensions;
}

Body default_body(std::uint32_t id, BodyClass body_class, double x_m, double y_m, double psi_rad) {
  return {id, body_class, x_m, y_m, psi_rad, default_dimensions(body_class), std::nullopt};
}

}  // namespace helmsman::camera
