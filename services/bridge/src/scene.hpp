#pragma once
// The live view's 3D scene and map position as Foxglove well-known messages
// (foxglove.SceneUpdate, foxglove.LocationFix; idl/foxglove/), built from a LivePicture.
// Pure. The scene is in frame "map", ENU as Foxglove's 3D panel expects (x east, y north,
// z up): a NED point (n, e) is (e, n, 0), a heading psi is the yaw pi/2 - psi.
#include <cstdint>
#include <string>
#include <vector>

#include "helmsman/vessel_io/local_frame.hpp"
#include "live_picture.hpp"

namespace helmsman::bridge_service::foxglove {

struct Vector3 {
  double x = 0.0, y = 0.0, z = 0.0;
};
struct Quaternion {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};
struct Pose {
  Vector3 position;
  Quaternion orientation;
};
struct Color {
  double r = 1.0, g = 1.0, b = 1.0, a = 1.0;
};
struct Cube {
  Pose pose;
  Vector3 size;  // [m]
  Color color;
};
enum class LineType { kLineStrip = 0, kLineLoop = 1, kLineList = 2 };
struct Line {
  LineType type = LineType::kLineStrip;
  Pose pose;
  double thickness = 0.05;  // [m], or [px] when scale_invariant
  bool scale_invariant = false;
  std::vector<Vector3> points;
  Color color;
};
struct Text {
  Pose pose;
  bool billboard = true;
  double font_size = 12.0;  // [px] (scale invariant)
  bool scale_invariant = true;
  Color color;
  std::string text;
};
// A SceneEntity with the primitives the live view uses (the others go out empty); lifetime
// 0: until replaced or deleted.
struct Entity {
  std::int64_t stamp_ns = 0;
  std::string frame_id = "map";
  std::string id;
  std::vector<Cube> cubes;
  std::vector<Line> lines;
  std::vector<Text> texts;
};
// Every update first deletes all entities (SceneEntityDeletion ALL at stamp_ns), so a
// vanished obstacle leaves the scene, then adds `entities`.
struct SceneUpdate {
  std::int64_t stamp_ns = 0;
  std::vector<Entity> entities;
};
struct LocationFix {
  std::int64_t stamp_ns = 0;
  std::string frame_id = "own";
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;
  double position_variance_m2 = 0.0;  // diagonal of the covariance (east, north, up) [m^2]
  double heading_rad = 0.0;           // clockwise from north [rad], as LocationFix.heading
  Vector3 velocity;                   // ENU [m/s]
};

// ENU frame helpers.
Vector3 to_enu(geometry::Vec2 ned, double up_m = 0.0);
Quaternion yaw_of_heading(double psi_rad);

}  // namespace helmsman::bridge_service::foxglove

namespace helmsman::bridge_service {

struct HullSize {
  double length_m = 0.97;  // the Tito Neri
  double beam_m = 0.30;
  double height_m = 0.25;  // drawn above the water [m]
};

// Entity ids: "own_ship", "track", "plan", "reference", "goal", "obstacle/<id>" (its outline
// and, with a mission, its margin ring). A part with no data is left out.
foxglove::SceneUpdate build_scene(const LivePicture& picture, const HullSize& hull,
                                  std::int64_t stamp_ns);

// The own ship's position on the map, nullopt without an own-ship state.
std::optional<foxglove::LocationFix> location_fix(const LivePicture& picture,
                                                  const vessel_io::LocalFrame& frame,
                                                  double position_std_m);

// The outline pushed out by margin_m: the convex hull of the outline's vertices each
// surrounded by a circle of that radius (segments per quarter turn), closed; for a convex
// outline the Minkowski sum with the disk, as the planner keeps it.
geometry::Polygon margin_ring(const geometry::Polygon& outline, double margin_m,
                              int segments_per_quarter = 4);

}  // namespace helmsman::bridge_service
