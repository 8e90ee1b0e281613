#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace helmsman::scenariotool {

void print_kpi_table(const lockstep::ScenarioResult& r, const std::string& controller) {
  const auto& k = r.kpis;
  std::fprintf(stderr, "scenario %s, controller %s, planner %s (lockstep)\n", r.name.c_str(),
               controller.c_str(), r.planner.mode.c_str());
  std::fprintf(stderr, "  %-26s %s%s%s\n", "success", r.success ? "yes" : "NO",
               r.failure.empty() ? "" : ": ", r.failure.c_str());
  std::fprintf(stderr, "  %-26s %d\n", "collisions", r.collisions);
  std::fprintf(stderr, "  %-26s %.3f m (margin %.2f m)\n", "min clearance", r.min_clearance_m,
               r.safety_margin_m);
  std::fprintf(stderr, "  %-26s %.3f m\n", "max path deviation", r.max_path_deviation_m);
  std::fprintf(stderr, "  %-26s %.3f m\n", "mean path deviation", k.mean_path_deviation_m);
  std::fprintf(stderr, "  %-26s %.3f m\n", "steady-state error", k.steady_state_error_m);
  std::fprintf(stderr, "  %-26s %.1f %%\n", "heading overshoot", k.heading_overshoot_pct);
  std::fprintf(stderr, "  %-26s %.1f s\n", "arrival time", r.arrival_time_s);
  std::fprintf(stderr, "  %-26s %.1f deg\n", "heading deviation at goal",
               r.goal_heading_deviation_deg);
  std::fprintf(stderr, "  %-26s %d replans, %d holds, p50 %.1f ms, p99 %.1f ms\n", "planner",
               r.planner.replans, r.planner.holds, r.planner.p50_ms, r.planner.p99_ms);
  for (const auto& a : k.actuators) {
    std::fprintf(stderr, "  %-26s TV %.2f, dominant %.3f Hz\n", a.name.c_str(), a.total_variation,
                 a.dominant_frequency_hz);
  }
  std::fprintf(stderr, "  %-26s %.1f s simulated in %.2f s\n", "time", r.simulated_s, r.wall_s);
}

void print_suite_header() {
  std::fprintf(stderr, "%-7s %-20s %-7s %7s %9s %9s %9s %9s %6s  %s\n", "run", "scenario",
               "success", "wall_s", "clear_m", "dev_m", "arrive_s", "plan_p99", "holds", "why");
}

// Written as each run ends (a suite takes minutes): i/N, the verdict and the run's wall time
// lead, so a line read alone is progress.
void print_suite_line(std::size_t index, std::size_t total, const lockstep::ScenarioResult& r) {
  const std::string run = std::to_string(index) + "/" + std::to_string(total);
  std::fprintf(stderr, "%-7s %-20s %-7s %7.1f %9.3f %9.3f %9.1f %7.1fms %6d  %s\n", run.c_str(),
               r.name.c_str(), r.success ? "yes" : "NO", r.wall_s, r.min_clearance_m,
               r.max_path_deviation_m, r.arrival_time_s, r.planner.p99_ms, r.planner.holds,
               r.failure.c_str());
  std::fflush(stderr);
}

void write_trace_csv(const std::string& path, const lockstep::ScenarioResult& r) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "t_s,x_m,y_m,psi_rad,ref_x_m,ref_y_m,mode\n";
  for (const auto& row : r.trace) {
    out << row.t_s << ',' << row.x_m << ',' << row.y_m << ',' << row.psi_rad << ',' << row.ref_x_m
        << ',' << row.ref_y_m << ',' << control::to_string(row.mode) << '\n';
  }
}

}  // namespace helmsman::scenariotool
