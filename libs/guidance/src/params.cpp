#include "helmsman/config/reader.hpp"
#include "helmsman/guidance/guidance_loop.hpp"

namespace helmsman::guidance {

GuidanceParams load_guidance_params(config::Reader& c, const std::string& source_dir) {
  GuidanceParams p;
  const auto file = c.existing_file("planner_file", "config/planner.yaml", source_dir);
  p.planner = planner::load_planner_config(file);
  p.receding = c.choice_or("mode", "receding", {"receding", "global"}) == "receding";
  p.state_timeout_s = c.number_or("state_timeout_s", p.state_timeout_s, {0.05, 60.0});
  p.obstacle_timeout_s = c.number_or("obstacle_timeout_s", p.obstacle_timeout_s, {0.05, 600.0});
  p.margin_growth_mps = c.number_or("margin_growth_mps", p.margin_growth_mps, {0.0, 5.0});
  p.static_speed_mps = c.number_or("static_speed_mps", p.static_speed_mps, {0.0, 1.0});
  p.plan_without_obstacle_source =
      c.boolean_or("plan_without_obstacle_source", p.plan_without_obstacle_source);
  p.global_steps = static_cast<int>(c.integer_or("global_steps", p.global_steps, 10, 2000));
  p.global_replan_tolerance_m =
      c.number_or("global_replan_tolerance_m", p.global_replan_tolerance_m, {0.0, 10.0});
  return p;
}

}  // namespace helmsman::guidance
