#pragma once
// The perception node's settings from config/perception.yaml (strict reader: unknown key,
// wrong type or out-of-range value -> config::ConfigError -> exit 2). The pipeline's
// parameters are the libs/perception structs, one YAML map per stage, keys = field names;
// the loader lives here so that libs/perception stays free of YAML and of libs/scenario.
#include <string>

#include "helmsman/config/reader.hpp"
#include "helmsman/perception/pipeline.hpp"
#include "helmsman/perception/world.hpp"
#include "helmsman/scenario/scenario.hpp"

namespace helmsman::perception_node {

// Where the camera pose of a frame comes from.
enum class PoseSource {
  kFrame,        // CameraFrame.position/orientation (the simulator and a camera node fill it)
  kVesselState,  // latest own-ship vessel_state + camera_mount (a camera without a pose)
};

struct PerceptionSettings {
  perception::PerceptionParams pipeline;
  std::string classes_file;  // class table, config/vessels/classes.yaml by default
  PoseSource pose_source = PoseSource::kFrame;
  std::string vessel_id = "own";       // own ship's VesselState.vessel_id
  perception::CameraExtrinsics mount;  // used with PoseSource::kVesselState
  double state_timeout_s = 0.5;    // a state further than this from the frame stamp is missing [s]
  double max_frame_age_s = 1.0;    // older frames (stamp vs this host's clock) are dropped [s]
  bool publish_tentative = false;  // also publish tracks not yet confirmed
};

// Reads the node's own keys (not heartbeat_period_s / dds: the skeleton's).
PerceptionSettings read_settings(config::Reader& r, const std::string& fallback_root);

// Stage parameters from a `pipeline:` map; absent keys keep the struct defaults.
perception::PerceptionParams read_pipeline_params(config::Reader r);

// Perception's class table from a classes.yaml: length, beam, freeboard (hull_height_m) and
// hull paint from the file; the layout cues (bow taper, superstructure fractions) stay those
// of `layout`, because the synthetic camera draws its own superstructure layout.
perception::ClassTable to_class_table(const scenario::ClassTable& file,
                                      const perception::ClassTable& layout = {});
perception::ClassTable load_class_table(const std::string& classes_yaml);

}  // namespace helmsman::perception_node
