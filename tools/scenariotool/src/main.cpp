// helmsman-scenario: scenario runs in lockstep (simulator, planner and controller cores in
// one process, simulated time) with the KPI table, and the scenario suite.
//   helmsman-scenario run FILE [--controller pid|mpc] [--fast] [--json] [...]
//   helmsman-scenario suite [--controller pid|mpc] [--json] [...]
//   helmsman-scenario imazu (--out DIR | --check DIR) [...]   (imazu.cpp)
// Text on stderr; with --json exactly one JSON object on stdout.
// Exit codes: 0 success, 1 a scenario failed, 2 bad usage or bad input.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "helmsman/cli/cli.hpp"
#include "helmsman/control/control_config.hpp"
#include "helmsman/lockstep/runner.hpp"
#include "helmsman/scoring/result_json.hpp"
#include "helmsman/support/repo_file.hpp"
#include "helmsman/vessel/params.hpp"
#include "imazu.hpp"
#include "report.hpp"
#include "run_folder.hpp"

namespace {

namespace fs = std::filesystem;
using namespace helmsman;
using cli::kExitFailed, cli::kExitOk, cli::kExitUsage;

constexpr const char* kNotes =
    R"(Also: helmsman-scenario imazu (--out DIR | --check DIR) [...] writes the 22 Imazu
encounter scenarios (imazu --help).

Success: goal reached within the scenario's duration, no collision (hull overlap with an
obstacle), clearance (vessel reference point to the nearest obstacle footprint) never below
the safety margin minus 0.23 m of tracking error.)";

struct Args {
  std::string command, file, controller, planner = "receding";
  std::string control_config, planner_config, scenarios, csv, run_dir;
  bool fast = false, json = false, truth = false;
};

// Returns an exit code when the command line ends the process (help, bad usage).
std::optional<int> parse(int argc, char** argv, Args& a) {
  cli::App app("helmsman-scenario",
               "Scenario runs in lockstep (simulator, planner and controller cores in one "
               "process, simulated time) with the KPI table, and the scenario suite.",
               "0 success, 1 a scenario failed, 2 bad usage or bad input");
  app.notes(kNotes);
  auto* run = app.add_subcommand("run", "one scenario; prints the KPI table");
  run->add_option("FILE", a.file, "scenario file")->required();
  app.add_subcommand("suite", "every config/scenarios/*.yaml, one line each and a summary");
  app.require_subcommand(1);
  app.add_option("--controller", a.controller, "overrides `controller` of the control config")
      ->check(cli::one_of({"pid", "mpc"}));
  app.add_flag("--fast", a.fast,
               "run: lockstep in one process (the only mode of this tool; the DDS services are "
               "run by ./helmsman up)");
  app.add_option("--planner", a.planner,
                 "receding (default, as helmsman-guidance): replan every 0.5 s; global: one MILP "
                 "over the route (the paper's way); auto: global without traffic")
      ->check(cli::one_of({"receding", "global", "auto"}));
  app.add_flag("--truth", a.truth,
               "planner and controller see the true state (default: sensor model)");
  app.add_option("--control-config", a.control_config, "default config/control.yaml")
      ->type_name("FILE");
  app.add_option("--planner-config", a.planner_config, "default config/planner.yaml")
      ->type_name("FILE");
  app.add_option("--scenarios", a.scenarios, "suite: default config/scenarios")->type_name("DIR");
  app.add_option("--csv", a.csv, "run: per control period t, true pose, reference, mode")
      ->type_name("FILE");
  app.add_option("--run-dir", a.run_dir,
                 "write the run folder (docs/run-folder.md) and its report "
                 "(DIR/report/index.html); suite: one DIR/<scenario>")
      ->type_name("DIR");
  cli::add_json(app, a.json);
  if (auto code = app.parse_args(argc, argv)) return code;
  a.command = app.command();
  return std::nullopt;
}

// A repository file from the working directory or one of its parents, else the source tree.
std::string repo_file(const std::string& given, const std::string& rel) {
  return given.empty() ? support::repo_file(rel, HELMSMAN_SOURCE_DIR) : given;
}

double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The control config for this scenario's vessel; keys only the service uses are accepted
// and ignored (the scenario names the vessel).
lockstep::RunSettings settings_for(const scenario::Scenario& s, const Args& a) {
  lockstep::RunSettings rs;
  auto r = config::Reader::load_file(repo_file(a.control_config, "config/control.yaml"));
  (void)r.text_or("vessel_file", "");
  (void)r.number_or("heartbeat_period_s", 0.5);
  (void)r.child_if("dds");
  const auto cfg =
      control::read_control_config(r, vessel::load_vessel_params(s.vessel_config_path));
  r.finish();
  rs.control = cfg.loop;
  rs.control_rate_hz = cfg.rate_hz;
  if (!a.controller.empty()) rs.control.controller = a.controller;
  rs.planner = planner::load_planner_config(repo_file(a.planner_config, "config/planner.yaml"));
  rs.planner_mode = a.planner == "global"     ? lockstep::PlannerMode::kGlobal
                    : a.planner == "receding" ? lockstep::PlannerMode::kReceding
                                              : lockstep::PlannerMode::kAutomatic;
  rs.measured_state = !a.truth;
  return rs;
}

// The run folder and its report; what was written goes to stderr.
void write_run_dir(const std::string& dir, const lockstep::ScenarioResult& r,
                   const nlohmann::json& kpis, const scenario::Scenario& s,
                   const lockstep::RunSettings& rs, const std::string& started_utc) {
  const auto w =
      scenariotool::write_run(scenariotool::to_run_folder(r, s, rs, kpis, started_utc), dir);
  std::string files;
  for (const auto& f : w.folder_files) files += " " + f;
  std::fprintf(stderr, "run folder %s:%s\n", dir.c_str(), files.c_str());
  files.clear();
  for (const auto& f : w.report.files) files += " " + f;
  std::fprintf(stderr, "report %s:%s\n", w.report.out_dir.c_str(), files.c_str());
  for (const auto& n : w.report.notes) std::fprintf(stderr, "  note: %s\n", n.c_str());
}

int run_one(const Args& a) {
  if (!a.fast) {
    std::fprintf(stderr,
                 "the DDS mode (real services) is run by ./helmsman up --scenario FILE; "
                 "this tool runs lockstep: add --fast\n");
    return kExitUsage;
  }
  const auto s = scenario::load(a.file);
  const auto rs = settings_for(s, a);
  const std::string started = scenariotool::utc_now();
  const auto r = lockstep::run_scenario(s, rs, wall_s);
  scenariotool::print_kpi_table(r, rs.control.controller);
  if (!a.csv.empty()) scenariotool::write_trace_csv(a.csv, r);
  const nlohmann::json kpis = scoring::result_json(r, rs.control.controller);
  if (!a.run_dir.empty()) write_run_dir(a.run_dir, r, kpis, s, rs, started);
  if (a.json) std::cout << kpis.dump() << std::endl;
  return r.success ? kExitOk : kExitFailed;
}

int run_suite(const Args& a) {
  const std::string dir = a.scenarios.empty() ? repo_file("", "config/scenarios") : a.scenarios;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error("no *.yaml scenario in " + dir);
  nlohmann::json list = nlohmann::json::array();
  int passed = 0;
  std::string controller;
  scenariotool::print_suite_header();
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto s = scenario::load(files[i].string());
    const auto rs = settings_for(s, a);
    controller = rs.control.controller;
    const std::string started = scenariotool::utc_now();
    const auto r = lockstep::run_scenario(s, rs, wall_s);
    scenariotool::print_suite_line(i + 1, files.size(), r);
    nlohmann::json kpis = scoring::result_json(r, controller);
    if (!a.run_dir.empty()) {
      write_run_dir((fs::path(a.run_dir) / s.name).string(), r, kpis, s, rs, started);
    }
    passed += r.success ? 1 : 0;
    list.push_back(std::move(kpis));
  }
  const bool all = passed == static_cast<int>(files.size());
  std::fprintf(stderr, "suite (%s): %d of %zu scenarios succeeded\n", controller.c_str(), passed,
               files.size());
  if (a.json) {
    std::cout << nlohmann::json{{"controller", controller},
                                {"scenarios", list},
                                {"succeeded", passed},
                                {"all_succeeded", all}}
                     .dump()
              << std::endl;
  }
  return all ? kExitOk : kExitFailed;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "imazu") {
    return scenariotool::imazu_main(argc - 1, argv + 1);
  }
  Args args;
  if (const auto code = parse(argc, argv, args)) return *code;
  return cli::run("helmsman-scenario", [&] {
    try {
      return args.command == "run" ? run_one(args) : run_suite(args);
    } catch (const config::ConfigError& e) {
      throw cli::UsageError(e.what());
    }
  });
}
