// helmsman-perctool: score the perception pipeline against the synthetic camera's ground
// truth (eval) or time it per stage (bench). Human-readable text goes to stderr; --json
// prints exactly one JSON object on stdout.
// Exit status: 0 ok, 1 eval missed a target (or a run failed), 2 bad usage.

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench.hpp"
#include "eval.hpp"
#include "helmsman/cli/cli.hpp"
#include "helmsman/frame_folder/frame_folder.hpp"
#include "helmsman/perception/params_yaml.hpp"
#include "helmsman/support/repo_file.hpp"

namespace {

using nlohmann::json;
namespace tool = helmsman::perctool;
namespace cli = helmsman::cli;

struct Options {
  std::string command;
  int frames = 0;
  std::uint64_t seed = 7;
  std::string bearing = "profile";
  std::string world = "basin";
  std::string config;
  std::string from_dir;
  std::string write_dir;
  bool verbose = false;
  bool json = false;
};

// Returns an exit code when the command line ends the process (help, bad usage).
std::optional<int> parse(int argc, char** argv, Options& o) {
  cli::App app("helmsman-perctool",
               "Perception pipeline (RGB-D vessel detection, pose, orientation, tracking) on "
               "frames of the synthetic D435i-like camera.",
               "0 ok, 1 eval missed a target (or a run failed), 2 bad usage or bad config");
  app.add_subcommand("eval",
                     "render a validation set (both vessel classes, all headings, own ship "
                     "anywhere, fixed seed; --world basin: ranges 1-10 m on flat water, hard: "
                     "1-15 m on waves with any paint, occlusions and bait objects) and score "
                     "detection recall and precision, class accuracy, orientation recall at "
                     "pi/8, position and size error, overall and by range band. Exits 1 if a "
                     "target is missed (basin: recall >= 0.99, orientation recall >= 0.90; "
                     "hard: recall >= 0.95, orientation recall >= 0.85; both: precision >= "
                     "0.95, position RMSE <= 0.15 m within 8 m).");
  app.add_subcommand("bench",
                     "time every stage per 848x480 frame of the five-vessel scene on one thread; "
                     "fps from the median wall-clock frame time, fps_cpu_time from thread CPU "
                     "time");
  app.require_subcommand(1);
  app.add_option("--config", o.config,
                 "perception config whose pipeline parameters are used (default "
                 "config/perception.yaml, as helmsman-perception)")
      ->type_name("FILE");
  app.add_option("--frames", o.frames, "frames (eval default 120, bench default 300)")
      ->check(cli::integer(1, 100'000));
  app.add_option("--seed", o.seed, "scene and noise seed (eval; default 7)")
      ->check(cli::integer(0));
  app.add_option("--world", o.world, "basin (default) or hard (eval)")
      ->check(cli::one_of({"basin", "hard"}));
  app.add_option("--bearing", o.bearing, "profile (default) or pca (eval)")
      ->check(cli::one_of({"profile", "pca"}));
  app.add_option("--from", o.from_dir,
                 "eval: score the frames of an RGB-D frame folder with ground truth (camtool "
                 "frames, --write-frames) instead of rendering; --world picks the range bands "
                 "and targets")
      ->type_name("DIR");
  app.add_option("--write-frames", o.write_dir,
                 "eval: also write the rendered validation set as an RGB-D frame folder")
      ->type_name("DIR");
  app.add_flag("--verbose", o.verbose, "one line per ground-truth object on stderr (eval)");
  cli::add_json(app, o.json);
  if (auto code = app.parse_args(argc, argv)) return code;
  o.command = app.command();
  if (o.frames == 0) o.frames = o.command == "eval" ? 120 : 300;
  return std::nullopt;
}

// The perception service's config file whose pipeline is scored, checked up front (a bad
// file is bad usage: exit 2).
std::string config_file(const std::string& given) {
  const std::string file =
      given.empty() ? helmsman::perception::shipped_perception_config() : given;
  try {
    (void)helmsman::perception::load_perception_params(file);
  } catch (const helmsman::config::ConfigError& e) {
    throw cli::UsageError(e.what());
  }
  std::cerr << "perception config: " << file << "\n";
  return file;
}

void print_eval(const json& r) {
  std::cerr << std::fixed << std::setprecision(3) << "perception eval: world "
            << r["world"].get<std::string>() << ", " << r["frames"] << " frames"
            << (r.contains("from") ? " from " + r["from"].get<std::string>()
                                   : ", seed " + r["seed"].dump())
            << ", bearing " << r["bearing_estimator"].get<std::string>() << ", "
            << r["ground_truths"] << " ground truths, " << r["detections"] << " vessel reports ("
            << r["non_vessel_reports"] << " other obstacles)\n"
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
  if (const auto code = parse(argc, argv, o)) return *code;
  return cli::run("helmsman-perctool", [&] {
    const std::string config = config_file(o.config);
    if (o.command == "eval") {
      const tool::World world = o.world == "hard" ? tool::World::kHard : tool::World::kBasin;
      if (!o.from_dir.empty() && !o.write_dir.empty()) {
        throw cli::UsageError("--from and --write-frames exclude each other");
      }
      json r;
      try {
        r = tool::run_eval(
            {o.frames, o.seed, o.bearing, o.verbose, config, world, o.from_dir, o.write_dir},
            tool::default_targets(world));
      } catch (const helmsman::frame_folder::FolderError& e) {
        throw cli::UsageError(e.what());  // a bad folder is bad input: exit 2
      }
      print_eval(r);
      if (o.json) std::cout << r.dump() << "\n";
      return r["targets_met"].get<bool>() ? 0 : 1;
    }
    const json r = tool::run_bench({o.frames, config});
    print_bench(r);
    if (o.json) std::cout << r.dump() << "\n";
    return 0;
  });
}
