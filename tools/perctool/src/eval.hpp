#pragma once
// Validation of the perception pipeline on frames rendered by the synthetic camera, scored
// against its ground truth (body poses and the body mask).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "helmsman/perception/params_yaml.hpp"

namespace helmsman::perctool {

// The synthetic world scored: `basin` (flat water, two known paints, no clutter) or `hard`
// (waves with camera heave and roll, glints, reflections, any paint, occlusions, bait
// objects, ranges to 15 m, exposure changes).
enum class World { kBasin, kHard };

struct EvalOptions {
  int frames = 120;                 // rendered frames, count
  std::uint64_t seed = 7;           // scene and noise seed
  std::string bearing = "profile";  // bearing estimator: profile | pca
  bool verbose = false;             // one line per ground-truth object on stderr
  // Perception service file whose pipeline and class table are scored (--config).
  std::string config_path = perception::shipped_perception_config();
  World world = World::kBasin;
  // Frames from an RGB-D frame folder with ground truth (libs/frame_folder) instead of
  // rendered ones; frames, seed and the world's renderer then unused (world: bands, targets).
  std::string from_dir;
  // Also write the rendered frames as a frame folder here.
  std::string write_dir;
};

struct EvalTargets {
  double recall = 0.99;
  double precision = 0.95;
  double orientation_recall_pi8 = 0.90;
  double position_rmse_m = 0.15;  // within 8 m
};

// The targets of issue 15 for a world (basin: as before; hard: recall and precision 0.95,
// orientation 0.85).
EvalTargets default_targets(World world);

// Runs the evaluation; the JSON object has the figures, per range band, and the targets.
nlohmann::json run_eval(const EvalOptions& options, const EvalTargets& targets = {});

}  // namespace helmsman::perctool
