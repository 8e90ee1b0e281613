// helmsman-simtool: offline sea trials on the simulated vessel.
//   helmsman-simtool identify [--json] [options]
//   helmsman-simtool manoeuvre turning|zigzag [--json] [options]
//   helmsman-simtool bench [--json] [--seconds S]
// Human text on stderr; with --json exactly one JSON object on stdout.
// Exit codes: 0 ok, 1 failed (bad config, fit or manoeuvre failed), 2 bad usage.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "helmsman/config/reader.hpp"

namespace {

constexpr int kOk = 0, kFailed = 1, kUsage = 2;
constexpr double kRad = std::numbers::pi / 180.0;

constexpr const char* kHelp = R"(usage: helmsman-simtool <command> [options]

commands:
  identify                 Nomoto K, T from a 45 deg step on both azimuths at steady surge
  manoeuvre turning        turning circle: advance, transfer, tactical/steady diameter
  manoeuvre zigzag         10/10 zig-zag: first and second overshoot angles
  bench                    vessel model steps per second (wall clock)

options:
  --json                   print exactly one JSON object on stdout (text goes to stderr)
  --vessel FILE            vessel config (default config/vessels/tito_neri.yaml)
  --surge-rps N            propeller speed during approach, rev/s (default 20)
  --settle-s S             straight approach before the test, s (default 40)
  --step-deg D             identify: steering step, deg (default 45)
  --record-s S             identify: recording time after the step, s (default 10)
  --repetitions N          identify: repetitions averaged (default 10)
  --no-noise               identify: fit the true heading instead of the sensor's
  --steering-deg D         manoeuvre: steering angle, deg (turning 35, zigzag 10)
  --switch-deg D           zigzag: heading change that reverses the steering (default 10)
  --seconds S              bench: measuring time, s (default 2)
  -h, --help               this text

Steering sign: positive turns the bow to starboard (both azimuths at minus the angle).
exit status: 0 ok, 1 failed, 2 bad usage
)";

struct Args {
  std::vector<std::string> words;             // command and sub-command
  std::map<std::string, std::string> values;  // --key value
  bool json = false, no_noise = false, help = false;
};

const std::vector<std::string> kValued{"--vessel",       "--surge-rps",  "--settle-s",
                                       "--step-deg",     "--record-s",   "--repetitions",
                                       "--steering-deg", "--switch-deg", "--seconds"};

std::optional<Args> parse(int argc, char** argv, std::string& error) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--json") {
      a.json = true;
    } else if (s == "--no-noise") {
      a.no_noise = true;
    } else if (s == "-h" || s == "--help" || s == "help") {
      a.help = true;
    } else if (std::find(kValued.begin(), kValued.end(), s) != kValued.end()) {
      if (i + 1 >= argc) return error = s + " needs a value", std::nullopt;
      a.values[s] = argv[++i];
    } else if (s.rfind("--", 0) == 0) {
      return error = "unknown option " + s, std::nullopt;
    } else {
      a.words.push_back(s);
    }
  }
  return a;
}

// A numeric option within [lo, hi]; throws std::invalid_argument with a message.
double number(const Args& a, const std::string& key, double fallback, double lo, double hi) {
  auto it = a.values.find(key);
  if (it == a.values.end()) return fallback;
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(it->second, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != it->second.size() || !std::isfinite(v) || v < lo || v > hi) {
    throw std::invalid_argument(key + " expects a number in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got '" + it->second + "'");
  }
  return v;
}

std::string default_vessel() {
  const std::string rel = "config/vessels/tito_neri.yaml";
  if (std::filesystem::exists(rel)) return rel;
  return std::string(HELMSMAN_SOURCE_DIR) + "/" + rel;
}

helmsman::vessel::ApproachSettings approach(const Args& a) {
  return {number(a, "--surge-rps", 20.0, 0.5, 60.0), number(a, "--settle-s", 40.0, 1.0, 600.0)};
}

nlohmann::json run(const Args& a, const helmsman::vessel::VesselParams& p, std::ostream& text) {
  namespace hs = helmsman::simtool;
  const std::string& cmd = a.words[0];
  if (cmd == "identify") {
    helmsman::vessel::IdentificationSettings s;
    const auto ap = approach(a);
    s.surge_speed_rps = ap.surge_speed_rps;
    s.settle_s = ap.settle_s;
    s.step_rad = number(a, "--step-deg", 45.0, 1.0, 120.0) * kRad;
    s.record_s = number(a, "--record-s", 10.0, 1.0, 300.0);
    s.repetitions = static_cast<int>(number(a, "--repetitions", 10, 1, 1000));
    s.sensor_noise = !a.no_noise;
    return hs::identify(p, s, text);
  }
  if (cmd == "bench") return hs::bench(p, number(a, "--seconds", 2.0, 0.1, 600.0), text);
  if (a.words[1] == "turning") {
    helmsman::vessel::TurningCircleSettings s;
    s.approach = approach(a);
    s.steering_rad = number(a, "--steering-deg", 35.0, 1.0, 120.0) * kRad;
    return hs::turning(p, s, text);
  }
  helmsman::vessel::ZigZagSettings s;
  s.approach = approach(a);
  s.steering_rad = number(a, "--steering-deg", 10.0, 1.0, 120.0) * kRad;
  s.switch_heading_rad = number(a, "--switch-deg", 10.0, 1.0, 90.0) * kRad;
  return hs::zigzag(p, s, text);
}

bool valid_command(const Args& a) {
  if (a.words.empty()) return false;
  const std::string& c = a.words[0];
  if (c == "identify" || c == "bench") return a.words.size() == 1;
  return c == "manoeuvre" && a.words.size() == 2 &&
         (a.words[1] == "turning" || a.words[1] == "zigzag");
}

int usage_error(const std::string& msg) {
  std::cerr << "helmsman-simtool: " << msg << "\n(see helmsman-simtool --help)\n";
  return kUsage;
}

}  // namespace

int main(int argc, char** argv) {
  std::string error;
  const std::optional<Args> args = parse(argc, argv, error);
  if (!args) return usage_error(error);
  if (args->help) {
    std::cerr << kHelp;
    return kOk;
  }
  if (!valid_command(*args))
    return usage_error("expected identify, manoeuvre turning|zigzag or bench");
  try {
    const auto it = args->values.find("--vessel");
    const auto params = helmsman::vessel::load_vessel_params(
        it != args->values.end() ? it->second : default_vessel());
    const nlohmann::json out = run(*args, params, std::cerr);
    if (args->json) std::cout << out.dump(2) << std::endl;
    return out.value("ok", false) ? kOk : kFailed;
  } catch (const std::invalid_argument& e) {
    return usage_error(e.what());
  } catch (const helmsman::config::ConfigError& e) {
    std::cerr << "helmsman-simtool: config error: " << e.what() << "\n";
    if (args->json) std::cout << nlohmann::json{{"ok", false}, {"error", e.what()}}.dump() << "\n";
    return kFailed;
  }
}
