#pragma once
// Receding-horizon replanning around the MilpPlanner: plan N steps from the current state,
// warm-started from the previous plan, under a solver time limit. Order of preference:
// the best verified plan found in time; else the previous plan shifted in time if it is
// still safe against the current obstacles; else the best evasive manoeuvre (a stop and
// hold only where stopping keeps the most clearance).

#include <map>
#include <optional>
#include <vector>

#include "helmsman/planner/colregs.hpp"
#include "helmsman/planner/evasive.hpp"
#include "helmsman/planner/milp_planner.hpp"

namespace helmsman::planner {

struct RecedingParams {
  int horizon_steps = 30;             // N [-]
  double dt_s = 0.5;                  // step of the plan [s]
  double replan_period_s = 0.5;       // caller's replanning interval [s] (2 Hz)
  double solver_time_limit_s = 0.07;  // limit per replan, model building included [s]
  // A start inside an obstacle's margin (tracking error) but still this far from its
  // footprint is planned from, with the lacking clearance paid back at this rate; nearer,
  // the problem is refused and the vessel holds [m, m/s].
  double min_recovery_clearance_m = 0.5;
  double margin_recovery_mps = 0.05;
  // The reference runs along the shortest route round the static obstacles (inflated by
  // the margin plus this) instead of straight at the goal, so the horizon is not trapped
  // in front of an obstacle wider than it can see round; negative: straight line [m].
  double route_extra_margin_m = 0.3;
  // The reference keeps the mission's schedule: when the vessel makes less than the
  // nominal speed along its route (giving way, stuck behind a slower vessel) the reference
  // runs ahead of it, up to this far, so falling behind costs in the MILP too and an
  // overtake can pay off; each replan otherwise restarts the reference at the vessel [m].
  double max_reference_lead_m = 4.0;
  // The last sample's deviation counts this many times (a tail cost): what the plan leaves
  // undone at the horizon's end outlasts it. Without it a vessel stuck behind a slower one
  // is never worth the side step of an overtake, whose gain comes after the horizon [-].
  double terminal_weight = 5.0;
  // The previous plan, shifted in time, is a fallback only while the vessel is within this
  // of where that plan puts it now [m].
  double max_fallback_offset_m = 0.5;
  // No MILP plan and no safe previous one: follow the best evasive manoeuvre (evasive.hpp)
  // instead of stopping, unless stopping keeps the most clearance. Off: stop and hold.
  bool evasive = true;
  EvasiveParams evasive_fan;
  // COLREGs mode (off: planning exactly as without it): each moving vessel's encounter is
  // classified (Rules 13-15) against the own ship on its reference course and keeps its
  // role until it is over (the closest approach passed and the target at least
  // colregs_rules.cpa_distance_m away), and the passing side it demands restricts the
  // MILP's faces (a wide berth of colregs_rules.cpa_distance_m on the wrong side). No plan
  // within the rules: the plan is made without them and says so (Plan::colregs_relaxed),
  // and the encounters restricted then stay unrestricted until they are over (a later
  // replan must not cut back across the target's bow to the side the rules wanted).
  // Rules 16-17: an encounter demanding a course alteration (starboard_alteration_rad)
  // gets one, once: the reference runs on the most starboard course demanded, held until
  // no encounter demands one or the closest approach foreseen when it began has passed;
  // the same encounter demands none after that. The MILP still avoids everything and keeps
  // the passing sides.
  bool colregs = false;
  ColregsParams colregs_rules;
};

// Defaults = config/planner.yaml `limits:` (a test compares them).
struct VesselLimits {
  double max_speed_mps = 0.5;                  // own ship speed limit [m/s]
  std::optional<double> max_accel_mps2 = 0.1;  // acceleration limit [m/s^2]; none: unlimited
  double nominal_speed_mps = 0.3;              // reference speed in receding mode [m/s]
  double safety_margin_m = 2.0;                // clearance to every obstacle footprint [m]
  // Global plans setting off from rest: the start cone's half-angle at t = 0 and how fast
  // it widens (PlanningProblem::start_cone_at) [rad, rad/s].
  double start_cone_rad = 0.35;
  double start_turn_rate_radps = 0.1;
};

// What the vessel knows at one replan; obstacles as observed at now_s.
struct ReplanInput {
  double now_s = 0.0;  // caller's clock [s]
  geometry::Vec2 position_m;
  std::optional<geometry::Vec2> velocity_mps;
  geometry::Vec2 goal_m;
  std::vector<Obstacle> obstacles;
};

class RecedingHorizonPlanner {
 public:
  RecedingHorizonPlanner(PlannerParams milp, RecedingParams receding, VesselLimits limits,
                         SecondsClock clock = {});

  // Plan times are relative to input.now_s.
  Plan replan(const ReplanInput& input);
  // The problem replan() would solve for this input (for tools and tests).
  PlanningProblem problem_for(const ReplanInput& input) const;
  void reset() {
    previous_.reset();
    lead_m_ = 0.0;
    lead_at_s_.reset();
    encounters_.clear();
    alteration_.reset();
    altered_now_ = false;
  }
  // COLREGs mode: the encounter of every vessel in one (by obstacle id) at the last replan.
  std::map<int, Encounter> encounters() const;
  // COLREGs mode: the course the reference is held on for Rules 16-17 at the last replan
  // (none: the route's) [rad, NED, clockwise from north].
  std::optional<double> altered_course_rad() const;

 private:
  struct Remembered {
    Encounter encounter;
    double course_rad;     // the target's course when classified
    bool relaxed = false;  // no plan kept its rule: unrestricted until it is over
    // Rules 16-17: the course alteration this encounter demanded has been taken; it is
    // not demanded again after its closest approach foreseen then [s].
    std::optional<double> acted_until_s;
  };
  // Sets the passing-side restrictions on p's obstacles; returns the ids restricted and
  // sets any_relaxed when an ongoing encounter was given up.
  // Also steers p's reference for Rules 16-17 (alter_course).
  std::vector<int> apply_colregs(PlanningProblem& p, double now_s, bool& any_relaxed);
  // The encounter with target id: the remembered one until it is over, else fresh.
  Remembered settled_encounter(int id, const VesselMotion& own, const VesselMotion& target,
                               const EncounterAssessment& fresh) const;
  // Rules 16-17: the alteration to starboard of the route's course now that encounter
  // demands, the target on target_course_rad relative to that course (0: none); notes when
  // it was first taken.
  double demanded_alteration(Remembered& encounter, const EncounterAssessment& fresh, double now_s,
                             double target_course_rad) const;
  void alter_course(PlanningProblem& p, double now_s, double route_course_rad,
                    double alteration_rad, double passed_at_s);
  // Plans within the rules; leaves problem steered as the rules demand (for the fallback).
  Plan colregs_plan(PlanningProblem& problem, double now_s,
                    const std::optional<std::vector<geometry::Vec2>>& warm);
  std::optional<std::vector<geometry::Vec2>> shifted_previous(double now_s, int steps) const;
  void forgive_start_deficits(PlanningProblem& p) const;
  void advance_lead(const ReplanInput& input, const PlanningProblem& p);
  Plan fallback(const PlanningProblem& problem, const ReplanInput& input, Plan failed) const;

  MilpPlanner planner_;
  RecedingParams receding_;
  VesselLimits limits_;
  SecondsClock clock_;
  struct Previous {
    double planned_at_s;
    std::vector<PlanPoint> points;
  };
  std::optional<Previous> previous_;
  double lead_m_ = 0.0;              // reference ahead of the vessel [m]
  std::optional<double> lead_at_s_;  // when lead_m_ was last advanced
  std::map<int, Remembered> encounters_;
  struct Alteration {
    double route_course_rad;  // the route's course when the alteration began
    double by_rad;            // the largest alteration demanded since, to starboard
    double until_s;           // held until then: the closest approach foreseen [s]
  };
  std::optional<Alteration> alteration_;
  bool altered_now_ = false;  // the last replan's reference was altered
};

}  // namespace helmsman::planner
