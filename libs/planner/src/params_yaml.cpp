#include "helmsman/planner/params_yaml.hpp"

namespace helmsman::planner {

namespace {

using config::Fields;
using config::kNonNegative;
using config::kPositive;
using config::Range;

// PlannerParams::terminal_weight is not a key: the receding planner sets it from
// receding.terminal_weight.
void milp_fields(Fields& f, PlannerParams& p) {
  // "ours": the name before continuous, kept so older config files still load.
  f.choice("formulation", p.formulation,
           {{"continuous", Formulation::kContinuous},
            {"ours", Formulation::kContinuous},
            {"paper", Formulation::kPaper}});
  f.number("cost_x", p.cost_x, kPositive);
  f.number("cost_y", p.cost_y, kPositive);
  f.integer("speed_polygon_sides", p.speed_polygon_sides, 4, 64);
  f.integer("accel_polygon_sides", p.accel_polygon_sides, 4, 64);
  f.number("time_limit_s", p.time_limit_s, Range{1e-3, 3600.0});
  f.integer("threads", p.threads, 1, 64);
  f.number("relative_gap", p.relative_gap, Range{0.0, 1.0});
  f.number("paper_big_m_m", p.paper_big_m_m, kPositive);
  f.number("clearance_buffer_m", p.clearance_buffer_m, kNonNegative);
  f.boolean("use_geometric_seed", p.use_geometric_seed);
  f.boolean("homotopy_seeds", p.homotopy_seeds);
  f.boolean("switch_descent", p.switch_descent);
  f.boolean("multi_seed_descent", p.multi_seed_descent);
  f.boolean("cut_generators", p.cut_generators);
  f.number("min_round_share", p.min_round_share, Range{0.0, 1.0});
  f.boolean("paper_semantics", p.paper_semantics);
  f.boolean("step_bound_cuts", p.step_bound_cuts);
  f.boolean("sloped_step_cuts", p.sloped_step_cuts);
  f.boolean("coupled_step_cut", p.coupled_step_cut);
}

// COLREGs mode: keys colregs and colregs_* of the receding section.
void colregs_fields(Fields& f, RecedingParams& p) {
  ColregsParams& c = p.colregs_rules;
  f.boolean("colregs", p.colregs);
  f.number("colregs_cpa_m", c.cpa_distance_m, Range{0.01, 1000.0});
  f.number("colregs_horizon_s", c.horizon_s, Range{0.1, 3600.0});
  f.number("colregs_head_on_course_deg", c.head_on_course_deg, Range{0.0, 45.0});
  f.number("colregs_head_on_bearing_deg", c.head_on_bearing_deg, Range{0.0, 45.0});
  f.number("colregs_min_speed_mps", c.min_speed_mps, Range{0.0, 10.0});
  f.choice("colregs_overtaking_side", c.overtaking_side,
           {{"any", TargetSide::kAny},
            {"port", TargetSide::kPort},
            {"starboard", TargetSide::kStarboard}});
  f.number("colregs_give_way_course_change_deg", c.give_way_course_change_deg, Range{0.0, 90.0});
  f.number("colregs_stand_on_action_tcpa_s", c.stand_on_action_tcpa_s, Range{0.0, 3600.0});
  f.number("colregs_stand_on_course_change_deg", c.stand_on_course_change_deg, Range{0.0, 90.0});
}

void receding_fields(Fields& f, RecedingParams& p) {
  f.integer("horizon_steps", p.horizon_steps, 2, 500);
  f.number("dt_s", p.dt_s, kPositive);
  f.number("replan_period_s", p.replan_period_s, kPositive);
  f.number("solver_time_limit_s", p.solver_time_limit_s, kPositive);
  f.number("min_recovery_clearance_m", p.min_recovery_clearance_m, kNonNegative);
  f.number("margin_recovery_mps", p.margin_recovery_mps, kNonNegative);
  f.number("route_extra_margin_m", p.route_extra_margin_m, {-1.0, 10.0});
  f.number("max_reference_lead_m", p.max_reference_lead_m, kNonNegative);
  f.number("terminal_weight", p.terminal_weight, Range{1.0, 1000.0});
  f.number("max_fallback_offset_m", p.max_fallback_offset_m, kPositive);
  f.boolean("evasive", p.evasive);
  colregs_fields(f, p);
}

void limits_fields(Fields& f, VesselLimits& p) {
  f.number("max_speed_mps", p.max_speed_mps, kPositive);
  f.number("nominal_speed_mps", p.nominal_speed_mps, kPositive);
  f.number("safety_margin_m", p.safety_margin_m, kNonNegative);
  f.number("start_cone_rad", p.start_cone_rad, Range{0.01, 1.39});
  f.number("start_turn_rate_radps", p.start_turn_rate_radps, Range{1e-3, 10.0});
  // 0 switches the acceleration limit off.
  double accel = p.max_accel_mps2.value_or(0.0);
  f.number("max_accel_mps2", accel, kNonNegative);
  p.max_accel_mps2 = accel > 0.0 ? std::optional<double>(accel) : std::nullopt;
}

void refine_fields(Fields& f, RefineParams& p) {
  f.boolean("enabled", p.enabled);
  f.number("fine_step_s", p.fine_step_s, Range{0.01, 60.0});
  f.number("jerk_weight", p.jerk_weight, kNonNegative);
  f.number("corridor_m", p.corridor_m, Range{0.0, 10.0});
}

void fields(Fields& f, PlannerConfig& c) {
  f.section("milp", [&](Fields& s) { milp_fields(s, c.milp); });
  f.section("receding", [&](Fields& s) { receding_fields(s, c.receding); });
  f.section("limits", [&](Fields& s) { limits_fields(s, c.limits); });
  f.section("refine", [&](Fields& s) { refine_fields(s, c.refine); });
}

}  // namespace

PlannerConfig read_planner_config(config::Reader& reader) {
  PlannerConfig c;
  config::FieldReader f(reader);
  fields(f, c);
  if (c.receding.solver_time_limit_s > c.receding.replan_period_s) {
    reader.fail("receding", "solver_time_limit_s must not exceed replan_period_s");
  }
  reader.finish();
  return c;
}

PlannerConfig load_planner_config(const std::string& path) {
  config::Reader reader = config::Reader::load_file(path);
  return read_planner_config(reader);
}

config::FieldValues describe(const PlannerConfig& c) {
  config::FieldValues out;
  config::FieldList f(out);
  PlannerConfig copy = c;
  fields(f, copy);
  return out;
}

std::string shipped_planner_config() { return config::shipped_file("config/planner.yaml"); }

}  // namespace helmsman::planner
