#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "helmsman/perception/params_yaml.hpp"
#include "helmsman/perception/pipeline.hpp"

namespace helmsman::perctool {

struct BenchOptions {
  int frames = 300;  // timed frames, count
  // Perception service file whose pipeline and class table are timed (--config).
  std::string config_path = perception::shipped_perception_config();
};

// Times every stage on 848x480 frames of the five-vessel scene, one thread.
nlohmann::json run_bench(const BenchOptions& options);

}  // namespace helmsman::perctool
