#pragma once
// COLREGs encounter classification (Rules 13-15) between the own ship and one target, and
// the passing side it demands. Pure geometry on positions and velocities (NED, headings
// clockwise from north, so a positive relative bearing is to starboard).

#include <numbers>
#include <optional>

#include "helmsman/geometry/plane.hpp"

namespace helmsman::planner {

enum class Encounter {
  kNone,             // no risk of collision (CPA too far, past, or beyond the horizon)
  kHeadOn,           // Rule 14: reciprocal or nearly reciprocal courses, target ahead
  kCrossingGiveWay,  // Rule 15: target crossing from own starboard side
  kCrossingStandOn,  // Rule 15: target crossing from own port side (Rule 17: stand on)
  kOvertaking,       // Rule 13: own ship comes up from more than 22.5 deg abaft its beam
  kOvertaken,        // Rule 13: the target overtakes the own ship (stand on)
};
const char* to_string(Encounter encounter);

// Side of the target (in the target's own frame) the own ship passes it on.
enum class TargetSide { kAny, kPort, kStarboard };
const char* to_string(TargetSide side);

// What the encounter demands of the own ship's path. Stand-on vessels ideally keep course
// and speed, but the planner still avoids them, so they are unrestricted.
enum class Manoeuvre {
  kUnrestricted,
  kPassPortToPort,  // head-on: own ship to starboard, the target stays on own port side
  kPassAstern,      // give-way crossing: never cross ahead of the target's bow
  kPassTargetPort,  // overtaking, when configured: on the target's port side
  kPassTargetStarboard,
};
const char* to_string(Manoeuvre manoeuvre);

struct ColregsParams {
  // Risk of collision: the closest point of approach (straight courses) nearer than this,
  // and ahead in time but not beyond the horizon [m, s].
  double cpa_distance_m = 4.0;
  double horizon_s = 60.0;
  // Head-on: courses reciprocal within this, and the target within this of own bow [deg].
  double head_on_course_deg = 10.0;
  double head_on_bearing_deg = 10.0;
  // Vessels slower than this are not under way: no encounter, an obstacle like any [m/s].
  double min_speed_mps = 0.05;
  // Rule 13 leaves the overtaking side free; a policy may fix it.
  TargetSide overtaking_side = TargetSide::kAny;
  // Rule 16: a give-way vessel (head-on, crossing from starboard) alters course to
  // starboard by at least this as soon as the risk of collision exists, early and large
  // enough to be seen; 0: only the passing side is enforced [deg].
  double give_way_course_change_deg = 30.0;
  // Rule 17: a stand-on vessel (crossing from port) keeps course and speed until the
  // closest approach is this near in time, the give-way vessel having done nothing, then
  // acts by altering course to starboard (17(c): not to port for a vessel on her port
  // side) by this; 0 s: never before the planner must avoid anyway [s, deg].
  double stand_on_action_tcpa_s = 20.0;
  double stand_on_course_change_deg = 30.0;
};

struct VesselMotion {
  geometry::Vec2 position_m;
  geometry::Vec2 velocity_mps;  // course and speed over ground
};

struct EncounterAssessment {
  Encounter encounter = Encounter::kNone;
  Manoeuvre manoeuvre = Manoeuvre::kUnrestricted;
  double tcpa_s = 0.0;  // time to the closest point of approach (negative: past) [s]
  double dcpa_m = 0.0;  // distance at it [m]
  // Bearing of the target relative to own course, and of the own ship relative to the
  // target's course, both in (-pi, pi], positive to starboard [rad].
  double relative_bearing_rad = 0.0;
  double aspect_rad = 0.0;
};

// Angle abaft the beam beyond which a vessel coming up is overtaking (Rule 13(b)) [rad].
inline constexpr double kOvertakingSectorRad = 112.5 * std::numbers::pi / 180.0;

EncounterAssessment classify_encounter(const VesselMotion& own, const VesselMotion& target,
                                       const ColregsParams& params);

// The manoeuvre an encounter demands under params (the overtaking policy).
Manoeuvre manoeuvre_for(Encounter encounter, const ColregsParams& params);

// Rules 16-17: the course alteration to starboard the encounter demands of the own ship
// with the closest approach tcpa_s ahead, the target on target_course_rad relative to own
// course (positive: to starboard) [rad]; 0: keep course (stand on, overtaking with the
// side free, no encounter). Head-on and give-way crossing: give_way_course_change_deg
// from the first assessment on. Crossing stand-on, once tcpa_s <= stand_on_action_tcpa_s:
// stand_on_course_change_deg, or, where that would leave the own ship within the change
// of the target's course (running beside a target crossing from the port quarter, the
// encounter never resolving), the target's course plus the change, so it passes ahead.
// Overtaken: 0 (an overtaker may pass on either side).
double starboard_alteration_rad(Encounter encounter, double tcpa_s, double target_course_rad,
                                const ColregsParams& params);

// The side of a target moving at target_velocity that the manoeuvre forbids, as an outward
// direction (unit, NED): the planner drops the faces of the target's footprint facing
// within 60 deg of it. Head-on: the target's starboard side; passing astern: its bow.
std::optional<geometry::Vec2> forbidden_direction(Manoeuvre manoeuvre,
                                                  geometry::Vec2 target_velocity_mps);

}  // namespace helmsman::planner
