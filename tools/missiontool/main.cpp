// helmsman-missiontool send: sets or replaces the mission of a running stack, as an
// operator on the boat would. Publishes helmsman/mission (reliable, transient_local) as the
// contract's `operator` once a subscriber (guidance) is matched, and waits until it is
// acknowledged. The mission is checked first (libs/mission): a goal or way-point inside a
// static obstacle's margin (the scenario's and the file's own), a non-finite number or a
// malformed file is refused with exit 2 and nothing is sent.
#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "helmsman/bus/header.hpp"
#include "helmsman/bus/mission.hpp"
#include "helmsman/bus/participant.hpp"
#include "helmsman/cli/cli.hpp"
#include "helmsman/mission/mission.hpp"

namespace {

namespace cli = helmsman::cli;
namespace mission = helmsman::mission;
using Clock = std::chrono::steady_clock;

struct Options {
  std::string file, goal, scenario, vessel_id = "own", id;
  std::optional<double> margin, speed;
  int domain = 0;
  std::string security_dir;  // empty: no DDS Security
  double wait_s = 10.0;
  bool check_only = false, json = false;
};

std::int64_t utc_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// "X,Y" in metres, two finite numbers.
helmsman::geometry::Vec2 parse_goal(const std::string& text) {
  const auto comma = text.find(',');
  const auto x = cli::parse_number(text.substr(0, comma));
  const auto y =
      comma == std::string::npos ? std::nullopt : cli::parse_number(text.substr(comma + 1));
  if (!x || !y)
    throw cli::UsageError("--goal '" + text + "': expected X,Y, two finite numbers [m]");
  return {*x, *y};
}

// The mission the options describe, completed from the scenario (if any); `obstacles`
// gets every static obstacle it is checked against.
mission::Mission build(const Options& o,
                       std::vector<helmsman::scenario::StaticObstacle>& obstacles) {
  mission::MissionContext context;
  if (!o.scenario.empty()) {
    context = mission::context_of(helmsman::scenario::load(o.scenario));
  } else {
    std::cerr << "helmsman-missiontool: no --scenario: only the mission file's obstacles are "
                 "checked\n";
  }
  mission::MissionFile file;
  if (!o.file.empty()) file = mission::load_mission_file(o.file);
  if (!o.goal.empty()) file.goal = parse_goal(o.goal);
  if (o.margin) file.safety_margin_m = o.margin;
  if (o.speed) file.nominal_speed_mps = o.speed;
  if (!o.id.empty()) file.id = o.id;
  obstacles = context.obstacles;
  obstacles.insert(obstacles.end(), file.obstacles.begin(), file.obstacles.end());
  return mission::complete(file, context, "operator-" + std::to_string(utc_ns() / 1'000'000'000));
}

helmsman::msg::Mission to_message(const mission::Mission& m, const std::string& vessel_id) {
  auto out = helmsman::bus::mission(vessel_id, helmsman::bus::header(utc_ns(), "ned", 0), m.id,
                                    m.goal, m.waypoints, m.nominal_speed_mps, m.safety_margin_m,
                                    m.goal_tolerance_m);
  // An operator's mission starts where the vessel is: no reference start pose.
  const double nan = std::nan("");
  out.start().x(nan);
  out.start().y(nan);
  out.start().psi(nan);
  return out;
}

// Publishes once a subscriber is matched; true when every matched reader acknowledged.
int publish(const helmsman::msg::Mission& m, const Options& o, int& matched) {
  helmsman::bus::ParticipantConfig pc;
  pc.domain = o.domain;
  pc.security.enabled = !o.security_dir.empty();
  pc.security.dir = o.security_dir;
  helmsman::bus::Participant p(pc, helmsman::contract::embedded(), "operator", nullptr);
  auto writer = p.writer<helmsman::msg::Mission>("helmsman/mission");
  const auto deadline = Clock::now() + std::chrono::duration<double>(o.wait_s);
  while (writer.matched() == 0 && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  matched = writer.matched();
  if (matched == 0) {
    std::cerr << "helmsman-missiontool: no subscriber of helmsman/mission on domain " << o.domain
              << " within " << o.wait_s << " s (is the stack up?)\n";
    return cli::kExitFailed;
  }
  if (!writer.write(m) || !writer.flush(o.wait_s)) {
    std::cerr << "helmsman-missiontool: the mission was not acknowledged by every subscriber\n";
    return cli::kExitFailed;
  }
  return cli::kExitOk;
}

int send(const Options& o) {
  if (o.file.empty() == o.goal.empty()) throw cli::UsageError("give a mission FILE or --goal X,Y");
  std::vector<helmsman::scenario::StaticObstacle> obstacles;
  mission::Mission m;
  try {
    m = build(o, obstacles);
  } catch (const helmsman::config::ConfigError& e) {  // a malformed mission or scenario file
    throw cli::UsageError(e.what());
  }
  const auto refused = mission::problems(m, obstacles);
  for (const auto& why : refused) std::cerr << "helmsman-missiontool: refused: " << why << "\n";
  if (!refused.empty()) return cli::kExitUsage;
  std::cerr << "mission '" << m.id << "': goal (" << m.goal.x << ", " << m.goal.y << "), "
            << m.waypoints.size() << " way-points, " << m.nominal_speed_mps << " m/s, margin "
            << m.safety_margin_m << " m; clear of " << obstacles.size() << " static obstacles\n";
  int matched = 0;
  const int rc = o.check_only ? cli::kExitOk : publish(to_message(m, o.vessel_id), o, matched);
  if (rc == cli::kExitOk && !o.check_only) {
    std::cerr << "sent to " << matched << " subscriber(s) of helmsman/mission\n";
  }
  if (o.json) {
    std::cout << nlohmann::json{{"mission_id", m.id},
                                {"goal", {m.goal.x, m.goal.y}},
                                {"safety_margin_m", m.safety_margin_m},
                                {"sent", rc == cli::kExitOk && !o.check_only},
                                {"subscribers", matched}}
                     .dump()
              << "\n";
  }
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  cli::App app("helmsman-missiontool",
               "Sets or replaces the mission of a running stack (helmsman/mission), as an "
               "operator on the boat would.",
               "0 sent (or valid, with --check-only), 1 no subscriber or not acknowledged, 2 bad "
               "usage or a refused mission (goal inside an obstacle's margin, not finite, "
               "malformed file)");
  app.notes(
      "The mission stays with the running services; the sender exits once it is acknowledged, "
      "so a service restarted later gets the scenario's mission again (send it anew).");
  Options o;
  auto* send_cmd = app.add_subcommand("send", "check the mission and publish it");
  app.require_subcommand(1);
  send_cmd->add_option("FILE", o.file, "mission file (libs/mission/README.md)");
  send_cmd->add_option("--goal", o.goal, "the goal instead of a file [m]")->type_name("X,Y");
  send_cmd
      ->add_option("--margin", o.margin,
                   "safety margin [m] (default: the file's, else the "
                   "scenario's)")
      ->check(cli::number(0.0, 100.0));
  send_cmd->add_option("--speed", o.speed, "nominal speed [m/s]")->check(cli::number(1e-3, 20.0));
  send_cmd
      ->add_option("--scenario", o.scenario,
                   "the running scenario: its static obstacles, speed and margin")
      ->check(CLI::ExistingFile);
  send_cmd->add_option("--id", o.id, "mission id (default operator-<UTC seconds>)");
  send_cmd->add_option("--vessel-id", o.vessel_id, "whose mission (default own)");
  send_cmd->add_option("--domain", o.domain, "DDS domain (default 0)")->check(cli::integer(0, 232));
  send_cmd
      ->add_option("--security", o.security_dir,
                   "send with DDS Security as the operator, credentials from DIR")
      ->type_name("DIR");
  send_cmd
      ->add_option("--wait", o.wait_s,
                   "wait for a subscriber / acknowledgement [s] "
                   "(default 10)")
      ->check(cli::number(0.1, 600.0));
  send_cmd->add_flag("--check-only", o.check_only, "check, do not send");
  cli::add_json(*send_cmd, o.json);
  if (const auto code = app.parse_args(argc, argv)) return *code;
  return cli::run(app, [&] { return send(o); });
}
