// helmsman-simtool: offline sea trials on the simulated vessel.
//   helmsman-simtool identify [--json] [options]
//   helmsman-simtool manoeuvre turning|zigzag [--json] [options]
//   helmsman-simtool bench [--json] [--seconds S]
//   helmsman-simtool fit RUN_DIR [--vessel START.yaml] [--out FITTED.yaml] [--json]
//   helmsman-simtool excite --run-dir DIR [--measured] [--json]
// Human text on stderr; with --json exactly one JSON object on stdout.
// Exit codes: 0 ok, 1 failed (bad config, fit or manoeuvre failed), 2 bad usage or a run
// folder the fit cannot use.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "fit_commands.hpp"
#include "helmsman/cli/cli.hpp"
#include "helmsman/config/reader.hpp"
#include "helmsman/support/repo_file.hpp"

namespace {

using helmsman::cli::kExitFailed, helmsman::cli::kExitOk;
constexpr double kRad = std::numbers::pi / 180.0;

struct Args {
  std::vector<std::string> words;  // command and sub-command
  std::string vessel;
  double surge_rps = 20.0, settle_s = 40.0, step_deg = 45.0, record_s = 10.0;
  int repetitions = 10;
  double steering_deg = 0.0;  // 0: the manoeuvre's own (turning 35, zigzag 10)
  double switch_deg = 10.0, seconds = 2.0;
  bool json = false, no_noise = false;
  std::string run_dir, out;  // fit: RUN_DIR, --out; excite: --run-dir
  helmsman::vessel_fit::FitSettings fit;
  helmsman::vessel_fit::ExcitationSettings excite;
};

void add_fit_options(CLI::App& app, CLI::App& fit, CLI::App& excite, Args& a) {
  namespace cli = helmsman::cli;
  fit.add_option("RUN_DIR", a.run_dir, "run folder with trace.csv and actuators.csv")->required();
  app.add_option("--out", a.out, "fit: write the fitted vessel file here")->type_name("FILE");
  app.add_option("--window-s", a.fit.window_s, "fit: simulation window [s] (default 8)")
      ->check(cli::number(0.5, 600.0));
  app.add_option("--refine-window-s", a.fit.refine_window_s,
                 "fit: second stage's window [s] (default 16; 0: none)")
      ->check(cli::number(0.0, 600.0));
  app.add_option("--max-evaluations", a.fit.max_evaluations,
                 "fit: model evaluations at most (default 4000)")
      ->check(cli::integer(10, 1000000));
  app.add_flag("--added-mass", a.fit.fit_added_mass,
               "fit: also fit the added-mass diagonal (x_udot, y_vdot, n_rdot)");
  excite.add_option("--run-dir", a.run_dir, "where to write the run folder")->required();
  app.add_flag("--measured", a.excite.measured_state,
               "excite: record the sensor model's measurement instead of the true state");
  app.add_option("--duration-s", a.excite.duration_s, "excite: trial length [s] (default 170)")
      ->check(cli::number(10.0, 3600.0));
  app.add_option("--seed", a.excite.seed, "excite: sensor noise seed (default 1)")
      ->check(cli::integer(0, 1000000000));
}

// Returns an exit code when the command line ends the process (help, bad usage).
std::optional<int> parse(int argc, char** argv, Args& a) {
  namespace cli = helmsman::cli;
  cli::App app("helmsman-simtool", "Offline sea trials on the simulated vessel.",
               "0 ok, 1 failed (bad config, fit or manoeuvre failed), 2 bad usage");
  app.notes(
      "Steering sign: positive turns the bow to starboard (both azimuths at minus the angle).");
  app.add_subcommand("identify", "Nomoto K, T from a 45 deg step on both azimuths at steady surge");
  auto* manoeuvre = app.add_subcommand("manoeuvre", "turning circle or 10/10 zig-zag");
  manoeuvre->add_subcommand("turning",
                            "turning circle: advance, transfer, tactical/steady diameter");
  manoeuvre->add_subcommand("zigzag", "10/10 zig-zag: first and second overshoot angles");
  manoeuvre->require_subcommand(1);
  app.add_subcommand("bench", "vessel model steps per second (wall clock)");
  auto* fit = app.add_subcommand(
      "fit", "fit damping and thrust coefficients to a run folder (NLopt, simulation error)");
  auto* excite = app.add_subcommand(
      "excite", "record an excitation trial (surge steps, zig-zag, turns) as a run folder");
  app.require_subcommand(1);
  app.add_option("--vessel", a.vessel, "vessel config (default config/vessels/tito_neri.yaml)")
      ->type_name("FILE");
  app.add_option("--surge-rps", a.surge_rps, "propeller speed during approach [rev/s] (default 20)")
      ->check(cli::number(0.5, 60.0));
  app.add_option("--settle-s", a.settle_s, "straight approach before the test [s] (default 40)")
      ->check(cli::number(1.0, 600.0));
  app.add_option("--step-deg", a.step_deg, "identify: steering step [deg] (default 45)")
      ->check(cli::number(1.0, 120.0));
  app.add_option("--record-s", a.record_s,
                 "identify: recording time after the step [s] (default 10)")
      ->check(cli::number(1.0, 300.0));
  app.add_option("--repetitions", a.repetitions, "identify: repetitions averaged (default 10)")
      ->check(cli::integer(1, 1000));
  app.add_flag("--no-noise", a.no_noise, "identify: fit the true heading instead of the sensor's");
  app.add_option("--steering-deg", a.steering_deg,
                 "manoeuvre: steering angle [deg] (turning 35, zigzag 10)")
      ->check(cli::number(1.0, 120.0));
  app.add_option("--switch-deg", a.switch_deg,
                 "zigzag: heading change that reverses the steering [deg] (default 10)")
      ->check(cli::number(1.0, 90.0));
  app.add_option("--seconds", a.seconds, "bench: measuring time [s] (default 2)")
      ->check(cli::number(0.1, 600.0));
  add_fit_options(app, *fit, *excite, a);
  cli::add_json(app, a.json);
  if (auto code = app.parse_args(argc, argv)) return code;
  a.words.push_back(app.command());
  if (a.words[0] == "manoeuvre")
    a.words.push_back(manoeuvre->get_subcommands().front()->get_name());
  return std::nullopt;
}

std::string default_vessel() {
  return helmsman::support::repo_file("config/vessels/tito_neri.yaml", HELMSMAN_SOURCE_DIR);
}

helmsman::vessel::ApproachSettings approach(const Args& a) { return {a.surge_rps, a.settle_s}; }

nlohmann::json run(const Args& a, const helmsman::vessel::VesselParams& p, std::ostream& text) {
  namespace hs = helmsman::simtool;
  const std::string& cmd = a.words[0];
  if (cmd == "identify") {
    helmsman::vessel::IdentificationSettings s;
    const auto ap = approach(a);
    s.surge_speed_rps = ap.surge_speed_rps;
    s.settle_s = ap.settle_s;
    s.step_rad = a.step_deg * kRad;
    s.record_s = a.record_s;
    s.repetitions = a.repetitions;
    s.sensor_noise = !a.no_noise;
    return hs::identify(p, s, text);
  }
  if (cmd == "bench") return hs::bench(p, a.seconds, text);
  if (a.words[1] == "turning") {
    helmsman::vessel::TurningCircleSettings s;
    s.approach = approach(a);
    s.steering_rad = (a.steering_deg > 0.0 ? a.steering_deg : 35.0) * kRad;
    return hs::turning(p, s, text);
  }
  helmsman::vessel::ZigZagSettings s;
  s.approach = approach(a);
  s.steering_rad = (a.steering_deg > 0.0 ? a.steering_deg : 10.0) * kRad;
  s.switch_heading_rad = a.switch_deg * kRad;
  return hs::zigzag(p, s, text);
}

// fit and excite: bad input (the run folder) is exit 2, a fit that did not converge 1.
int run_fit_tool(const Args& a) {
  return helmsman::cli::run("helmsman-simtool", [&] {
    const std::string vessel = a.vessel.empty() ? default_vessel() : a.vessel;
    nlohmann::json out;
    try {
      if (a.words[0] == "fit") {
        out = helmsman::simtool::fit({a.run_dir, vessel, a.out, a.fit}, std::cerr);
      } else {
        const auto params = helmsman::vessel::load_vessel_params(vessel);
        out = helmsman::simtool::excite(params, a.excite, a.run_dir, std::cerr);
      }
    } catch (const std::exception& e) {
      if (a.json) std::cout << nlohmann::json{{"ok", false}, {"error", e.what()}}.dump() << "\n";
      throw;
    }
    if (a.json) std::cout << out.dump(2) << std::endl;
    return out.value("ok", false) ? kExitOk : kExitFailed;
  });
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (const auto code = parse(argc, argv, args)) return *code;
  if (args.words[0] == "fit" || args.words[0] == "excite") return run_fit_tool(args);
  try {
    const auto params =
        helmsman::vessel::load_vessel_params(args.vessel.empty() ? default_vessel() : args.vessel);
    const nlohmann::json out = run(args, params, std::cerr);
    if (args.json) std::cout << out.dump(2) << std::endl;
    return out.value("ok", false) ? kExitOk : kExitFailed;
  } catch (const helmsman::config::ConfigError& e) {
    std::cerr << "helmsman-simtool: config error: " << e.what() << "\n";
    if (args.json) std::cout << nlohmann::json{{"ok", false}, {"error", e.what()}}.dump() << "\n";
    return kExitFailed;
  }
}
