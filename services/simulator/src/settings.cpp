#include "settings.hpp"

#include <filesystem>

namespace helmsman::simulator {
namespace {

namespace fs = std::filesystem;

// A relative scenario path works from the working directory, from next to the config file
// (or any parent: config/simulator.yaml names config/scenarios/... from the repo root) and
// from the source tree, so the binary runs the same from the repo root or a build folder.
std::string resolve_scenario(config::Reader& r, const std::string& value,
                             const std::string& repo_root) {
  const fs::path p(value);
  if (p.is_absolute()) {
    if (!fs::exists(p)) r.fail("scenario", "file '" + value + "' does not exist");
    return value;
  }
  if (fs::exists(p)) return fs::absolute(p).lexically_normal().string();
  if (fs::exists(fs::path(r.file()))) {
    for (fs::path d = fs::absolute(fs::path(r.file())).parent_path();; d = d.parent_path()) {
      if (fs::exists(d / p)) return (d / p).lexically_normal().string();
      if (d.parent_path() == d) break;
    }
  }
  if (!repo_root.empty() && fs::exists(fs::path(repo_root) / p)) {
    return (fs::path(repo_root) / p).lexically_normal().string();
  }
  r.fail("scenario", "file '" + value +
                         "' not found in the working directory, next to the config file or in " +
                         "the repository root");
}

CameraSettings read_camera(std::optional<config::Reader> r) {
  CameraSettings c;
  if (!r) return c;
  c.enabled = r->boolean_or("enabled", c.enabled);
  c.rate_hz = r->number_or("rate_hz", c.rate_hz, {0.1, 30.0});
  c.camera_id = r->text_or("camera_id", c.camera_id);
  c.max_range_m = r->number_or("max_range_m", c.max_range_m, {1.0, 65.0});
  r->finish();
  return c;
}

}  // namespace

SimulatorSettings read_settings(config::Reader& config, const std::string& repo_root,
                                double contract_command_deadline_s) {
  SimulatorSettings s;
  s.scenario_path = resolve_scenario(
      config, config.text_or("scenario", "config/scenarios/paper.yaml"), repo_root);
  s.step_rate_hz = config.number_or("step_rate_hz", s.step_rate_hz, {10.0, 1000.0});
  s.truth_rate_hz = config.number_or("truth_rate_hz", s.truth_rate_hz, {0.1, 100.0});
  s.command_timeout_s =
      config.number_or("command_timeout_s", contract_command_deadline_s, {0.02, 10.0});
  s.goal_tolerance_m = config.number_or("goal_tolerance_m", s.goal_tolerance_m, {0.01, 100.0});
  s.camera = read_camera(config.child_if("camera"));
  return s;
}

}  // namespace helmsman::simulator
