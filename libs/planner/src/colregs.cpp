#include "helmsman/planner/colregs.hpp"

#include <cmath>
#include <numbers>

#include "helmsman/support/enum_table.hpp"

namespace helmsman::planner {

namespace {

constexpr double kPi = std::numbers::pi;

double radians(double deg) { return deg * kPi / 180.0; }

// Angle into (-pi, pi].
double wrapped(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

double course_of(geometry::Vec2 v) { return std::atan2(v.y, v.x); }

// The rules' geometry once a risk of collision exists.
Encounter by_geometry(const EncounterAssessment& a, double own_course, double target_course,
                      const ColregsParams& params) {
  // Rule 13 first: an overtaking vessel keeps out of the way whatever the bearing says.
  if (std::abs(a.aspect_rad) > kOvertakingSectorRad) return Encounter::kOvertaking;
  if (std::abs(a.relative_bearing_rad) > kOvertakingSectorRad) return Encounter::kOvertaken;
  const double reciprocity = std::abs(wrapped(target_course - own_course + kPi));
  if (reciprocity <= radians(params.head_on_course_deg) &&
      std::abs(a.relative_bearing_rad) <= radians(params.head_on_bearing_deg)) {
    return Encounter::kHeadOn;
  }
  // Dead ahead on a crossing course counts as starboard: giving way is the safe doubt.
  return a.relative_bearing_rad >= 0.0 ? Encounter::kCrossingGiveWay : Encounter::kCrossingStandOn;
}

}  // namespace

EncounterAssessment classify_encounter(const VesselMotion& own, const VesselMotion& target,
                                       const ColregsParams& params) {
  EncounterAssessment a;
  const geometry::Vec2 r = target.position_m - own.position_m;
  const geometry::Vec2 w = target.velocity_mps - own.velocity_mps;
  const double closing = dot(w, w);
  a.tcpa_s = closing > 1e-12 ? -dot(r, w) / closing : 0.0;
  a.dcpa_m = norm(r + a.tcpa_s * w);
  const bool under_way = norm(own.velocity_mps) >= params.min_speed_mps &&
                         norm(target.velocity_mps) >= params.min_speed_mps;
  const bool all_finite = is_finite(r) && is_finite(w);
  if (!under_way || !all_finite || closing <= 1e-12) return a;
  const double own_course = course_of(own.velocity_mps);
  const double target_course = course_of(target.velocity_mps);
  a.relative_bearing_rad = wrapped(course_of(r) - own_course);
  a.aspect_rad = wrapped(course_of(-1.0 * r) - target_course);
  const bool risk =
      a.tcpa_s > 0.0 && a.tcpa_s <= params.horizon_s && a.dcpa_m < params.cpa_distance_m;
  if (!risk) return a;
  a.encounter = by_geometry(a, own_course, target_course, params);
  a.manoeuvre = manoeuvre_for(a.encounter, params);
  return a;
}

Manoeuvre manoeuvre_for(Encounter encounter, const ColregsParams& params) {
  switch (encounter) {
    case Encounter::kHeadOn:
      return Manoeuvre::kPassPortToPort;
    case Encounter::kCrossingGiveWay:
      return Manoeuvre::kPassAstern;
    case Encounter::kOvertaking:
      if (params.overtaking_side == TargetSide::kPort) return Manoeuvre::kPassTargetPort;
      if (params.overtaking_side == TargetSide::kStarboard) return Manoeuvre::kPassTargetStarboard;
      return Manoeuvre::kUnrestricted;
    default:
      return Manoeuvre::kUnrestricted;
  }
}

double starboard_alteration_rad(Encounter encounter, double tcpa_s, double target_course_rad,
                                const ColregsParams& params) {
  switch (encounter) {
    case Encounter::kHeadOn:
    case Encounter::kCrossingGiveWay:
      return radians(params.give_way_course_change_deg);
    case Encounter::kCrossingStandOn: {
      if (!(tcpa_s <= params.stand_on_action_tcpa_s)) return 0.0;
      const double change = radians(params.stand_on_course_change_deg);
      const double relative = wrapped(target_course_rad);
      return relative > 0.0 && relative < 2.0 * change ? relative + change : change;
    }
    default:
      return 0.0;
  }
}

std::optional<geometry::Vec2> forbidden_direction(Manoeuvre manoeuvre,
                                                  geometry::Vec2 target_velocity_mps) {
  const double speed = norm(target_velocity_mps);
  if (manoeuvre == Manoeuvre::kUnrestricted || !(speed > 0.0) || !std::isfinite(speed)) {
    return std::nullopt;
  }
  const geometry::Vec2 bow = (1.0 / speed) * target_velocity_mps;
  const geometry::Vec2 starboard{-bow.y, bow.x};
  switch (manoeuvre) {
    case Manoeuvre::kPassPortToPort:
    case Manoeuvre::kPassTargetPort:
      return starboard;
    case Manoeuvre::kPassTargetStarboard:
      return -1.0 * starboard;
    case Manoeuvre::kPassAstern:
      return bow;
    default:
      return std::nullopt;
  }
}

constexpr std::array kEncounterNames{
    "none", "head_on", "crossing_give_way", "crossing_stand_on", "overtaking", "overtaken"};
static_assert(support::covers<Encounter::kOvertaken>(kEncounterNames));
constexpr std::array kTargetSideNames{"any", "port", "starboard"};
static_assert(support::covers<TargetSide::kStarboard>(kTargetSideNames));
constexpr std::array kManoeuvreNames{"unrestricted", "pass_port_to_port", "pass_astern",
                                     "pass_target_port", "pass_target_starboard"};
static_assert(support::covers<Manoeuvre::kPassTargetStarboard>(kManoeuvreNames));

const char* to_string(Encounter e) { return support::lookup(kEncounterNames, e, "?"); }
const char* to_string(TargetSide s) { return support::lookup(kTargetSideNames, s, "any"); }
const char* to_string(Manoeuvre m) { return support::lookup(kManoeuvreNames, m, "?"); }

}  // namespace helmsman::planner
