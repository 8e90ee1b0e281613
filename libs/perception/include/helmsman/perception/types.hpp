#pragma once
// Core value types shared by the perception stages. World frame NED (x north, y east,
// z down, water at z = 0); headings clockwise from north in [-pi, pi].

#include <array>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string_view>

namespace helmsman::perception {

// The classes the detector tells apart (the paper's two vessel classes plus "something
// standing on the water that is neither").
enum class VesselClass : std::uint8_t { kUnknown, kTugboat, kOffshoreVessel };

const char* to_string(VesselClass c);
// The class named as to_string names it, if any.
std::optional<VesselClass> vessel_class_named(std::string_view name);

// What perception knows about a class: the look-up table the paper uses for the beam,
// extended with the layout cues the bearing estimator needs for bow/stern.
struct VesselClassInfo {
  double length_m = 1.0;             // overall length, m
  double beam_m = 0.3;               // overall beam, m
  double freeboard_m = 0.1;          // hull top above the waterline, m
  double bow_taper_of_length = 0.2;  // length of the tapering bow / length
  bool rounded_bow = false;          // elliptical (tug) or pointed (offshore) bow outline
  // Superstructure (deckhouse, bridge, funnel) as one box, in fractions of L and B; its
  // position fore or aft of midships is the hull-shape cue for bow versus stern.
  double superstructure_centre_of_length = 0.0;         // box centre forward of midships / L
  double superstructure_length_of_length = 0.25;        // box length / L
  double superstructure_beam_of_beam = 0.8;             // box beam / B
  std::array<std::uint8_t, 3> hull_rgb{128, 128, 128};  // hull paint, for the colour classifier
  // Top of the superstructure's main block (wheelhouse, bridge) in freeboards: the height
  // cue of the shape classifier (a thin mast above it hardly shows in the cloud).
  double top_of_freeboard = 2.0;
};

// Look-up table by class. Length, beam, freeboard and hull paint default to
// config/vessels/classes.yaml (tug 0.97 x 0.30 x 0.10 m, offshore 1.50 x 0.33 x 0.12 m),
// which the simulator renders; the layout fractions follow the synthetic camera's bodies
// (wheelhouse amidships on the tug, accommodation forward on the offshore vessel).
struct ClassTable {
  VesselClassInfo tugboat{0.97, 0.30, 0.10, 0.28, true, 0.06, 0.24, 0.72, {200, 40, 35}, 2.1};
  VesselClassInfo offshore_vessel{1.50, 0.33, 0.12, 0.18,          false,
                                  0.24, 0.26, 0.90, {30, 60, 140}, 2.9};
  const VesselClassInfo& operator[](VesselClass c) const {
    return c == VesselClass::kOffshoreVessel ? offshore_vessel : tugboat;
  }
};

// Axis-aligned image box in full-resolution pixels, [u_min, u_max) x [v_min, v_max).
struct ImageBox {
  int u_min = 0, v_min = 0, u_max = 0, v_max = 0;
  int width() const { return u_max - u_min; }
  int height() const { return v_max - v_min; }
  long area() const { return width() > 0 && height() > 0 ? long(width()) * height() : 0; }
};

double intersection_over_union(const ImageBox& a, const ImageBox& b);

// Angle wrapped to [-pi, pi].
double wrap_angle(double a_rad);

}  // namespace helmsman::perception
