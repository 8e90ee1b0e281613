#pragma once
// What the synthetic camera sees: the own ship's pose and a list of bodies on the water.
// Deliberately a plain struct, independent of the scenario library (a converter lives
// with whoever owns both). World frame NED (x north, y east, z down, water at z = 0);
// body frame x forward, y starboard; psi clockwise from north.

#include <cstdint>
#include <optional>
#include <vector>

namespace helmsman::camera {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb8&, const Rgb8&) = default;
};

enum class BodyClass : std::uint8_t {
  kTugboat,         // paper class 1: short, beamy, wheelhouse amidships
  kOffshoreVessel,  // paper class 2: long, superstructure forward, open aft deck
  kStaticBox,       // quay wall, pontoon, buoy: a plain box standing on the water
};

// Overall dimensions of a body. The superstructure of a vessel scales with these.
struct BodyDimensions {
  double length_m = 1.0;  // along body x
  double beam_m = 0.3;    // along body y
  double height_m = 0.1;  // hull freeboard (vessels) or box height (static), above water
};

// Model-scale (about 1:30) dimensions per class, as used by default_body().
BodyDimensions default_dimensions(BodyClass body_class);

struct Body {
  std::uint32_t id = 1;  // ground-truth label written to the body mask; must not be 0
  BodyClass body_class = BodyClass::kTugboat;
  double x_m = 0.0;      // NED north of the body origin (centre of the waterline box), m
  double y_m = 0.0;      // NED east, m
  double psi_rad = 0.0;  // heading, clockwise from north, rad
  BodyDimensions dimensions;
  std::optional<Rgb8> colour;  // overrides the class's main colour (hull or box) if set
};

// A body of the class's default dimensions.
Body default_body(std::uint32_t id, BodyClass body_class, double x_m, double y_m, double psi_rad);

struct OwnShipPose {
  double x_m = 0.0;      // NED north, m
  double y_m = 0.0;      // NED east, m
  double psi_rad = 0.0;  // heading, clockwise from north, rad
};

struct Scene {
  OwnShipPose own_ship;
  std::vector<Body> bodies;
};

}  // namespace helmsman::camera
