// helmsman-perctool: score the perception pipeline against the synthetic camera's ground
// truth (eval) or time it per stage (bench). Human-readable text goes to stderr; --json
// prints exactly one JSON object on stdout.
// Exit status: 0 ok, 1 eval missed a target (or a run failed), 2 bad usage.

#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench.hpp"
#include "eval.hpp"

namespace {

using nlohmann::json;
namespace tool = helmsman::perctool;

constexpr const char* kUsage = R"(usage: helmsman-perctool <command> [options]

Perception pipeline (RGB-D vessel detection, pose, orientation, tracking) on frames of
the synthetic D435i-like camera.

commands:
  eval     render a validation set (both vessel classes, ranges 1-10 m, all headings,
           own ship anywhere, fixed seed) and score detection recall and precision,
           class accuracy, orientation recall at pi/8, position and size error, overall
           and by range band. Exits 1 if a target is missed (recall >= 0.99,
           orientation recall >= 0.90, position RMSE <= 0.15 m within 8 m).
  bench    time every stage per 848x480 frame of the five-vessel scene on one thread;
           fps from the median wall-clock frame time, fps_cpu_time from thread CPU time

options:
  --frames N        frames (eval default 120, bench default 300)
  --seed S          scene and noise seed (eval; default 7)
  --bearing NAME    profile (default) or pca (eval)
  --verbose         one line per ground-truth object on stderr (eval)
  --json            one JSON object on stdout
  -h, --help        this text
)";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string command;
  int frames = 0;
  std::uint64_t seed = 7;
  std::string bearing = "profile";
  bool verbose = false;
  bool json = false;
  bool help = false;
};

long long to_integer(const std::string& flag, const std::string& text, long long min) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || v < min) throw UsageError(flag + ": bad value '" + text + "'");
  return v;
}

Options parse(const std::vector<std::string>& args) {
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "-h" || a == "--help") {
      o.help = true;
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--verbose") {
      o.verbose = true;
    } else if (a == "--frames") {
      o.frames = int(std::min(to_integer(a, value(), 1), 100'000LL));
    } else if (a == "--seed") {
      o.seed = std::uint64_t(to_integer(a, value(), 0));
    } else if (a == "--bearing") {
      o.bearing = value();
      if (o.bearing != "profile" && o.bearing != "pca")
        throw UsageError("--bearing: profile or pca");
    } else if (o.command.empty() && !a.starts_with("-")) {
      o.command = a;
    } else {
      throw UsageError("unknown argument '" + a + "'");
    }
  }
  if (o.help) return o;
  if (o.command != "eval" && o.command != "bench") {
    throw UsageError(o.command.empty() ? "no command given"
                                       : "unknown command '" + o.command + "'");
  }
  if (o.frames == 0) o.frames = o.command == "eval" ? 120 : 300;
  return o;
}

void print_eval(const json& r) {
  std::cerr << std::fixed << std::setprecision(3) << "perception eval: " << r["frames"]
            << " frames, seed " << r["seed"] << ", bearing "
            << r["bearing_estimator"].get<std::string>() << ", " << r["ground_truths"]
            << " ground truths, " << r["detections"] << " detections\n"
            << "  recall " << r["recall"].get<double>() << ", precision "
            << r["precision"].get<double>() << ", class accuracy "
            << r["class_accuracy"].get<double>() << "\n"
            << "  orientation recall at pi/8 " << r["orientation_recall_pi8"].get<double>()
            << " (axis only " << r["axis_recall_pi8"].get<double>() << "), median heading error "
            << r["heading_error_median_rad"].get<double>() << " rad\n"
            << "  position RMSE " << r["position_rmse_m"].get<double>() << " m within 8 m ("
            << r["position_rmse_all_m"].get<double>() << " m all), length MAE "
            << r["length_mae_m"].get<double>() << " m, beam MAE " << r["beam_mae_m"].get<double>()
            << " m\n  by range:    n  recall  class  orient  axis   pos_rmse\n";
  for (const json& b : r["by_range"]) {
    std::cerr << "    " << std::setw(2) << int(b["range_m"][0].get<double>()) << "-" << std::setw(2)
              << int(b["range_m"][1].get<double>()) << " m " << std::setw(4) << b["ground_truths"]
              << "  " << b["recall"].get<double>() << "  " << b["class_accuracy"].get<double>()
              << "  " << b["orientation_recall_pi8"].get<double>() << "  "
              << b["axis_recall_pi8"].get<double>() << "  " << b["position_rmse_m"].get<double>()
              << "\n";
  }
  std::cerr << "  targets " << (r["targets_met"].get<bool>() ? "met" : "MISSED") << "\n";
}

void print_bench(const json& r) {
  std::cerr << std::fixed << std::setprecision(2) << "perception bench: " << r["width"] << "x"
            << r["height"] << ", " << r["scene"].get<std::string>() << ", " << r["frames"]
            << " frames on 1 thread\n";
  for (const char* name :
       {"depth_processing", "water_plane", "detection", "roi_cluster_bearing", "tracking"}) {
    const json& s = r["stages"][name];
    std::cerr << "  " << std::setw(20) << name << " " << s["median_ms"].get<double>() << " ms (p90 "
              << s["p90_ms"].get<double>() << ")\n";
  }
  std::cerr << "  total median " << r["ms_per_frame_median"].get<double>()
            << " ms = " << r["fps"].get<double>()
            << " fps (thread CPU time: " << r["fps_cpu_time"].get<double>()
            << " fps)\n  depth filters alone:";
  for (const auto& [name, s] : r["depth_filters_standalone"].items()) {
    std::cerr << " " << name << " " << s["median_ms"].get<double>() << " ms";
  }
  std::cerr << "\n  machine: " << r["cpu_model"].get<std::string>() << ", " << r["cores"]
            << " cores\n";
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = parse(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::cerr << "helmsman-perctool: " << e.what() << "\n\n" << kUsage;
    return 2;
  }
  if (o.help) {
    std::cerr << kUsage;
    return 0;
  }
  try {
    if (o.command == "eval") {
      const json r = tool::run_eval({o.frames, o.seed, o.bearing, o.verbose});
      print_eval(r);
      if (o.json) std::cout << r.dump() << "\n";
      return r["targets_met"].get<bool>() ? 0 : 1;
    }
    const json r = tool::run_bench({o.frames});
    print_bench(r);
    if (o.json) std::cout << r.dump() << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "helmsman-perctool: " << e.what() << "\n";
    return 1;
  }
}
