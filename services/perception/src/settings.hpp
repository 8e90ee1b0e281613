#pragma once
// The perception node's settings from config/perception.yaml (strict reader: unknown key,
// wrong type or out-of-range value -> config::ConfigError -> exit 2). The pipeline's
// parameters are the libs/perception structs, read by that library's loader
// (helmsman::perception_config), which the offline tools use on the same file.
#include <string>

#include "helmsman/config/reader.hpp"
#include "helmsman/perception/params_yaml.hpp"
#include "helmsman/perception/pipeline.hpp"
#include "helmsman/perception/world.hpp"

namespace helmsman::perception_service {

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
  double state_timeout_s = 0.5;  // a state further than this from the frame stamp is missing [s]
  double max_frame_age_s = 1.0;  // older frames (stamp vs this host's clock) are dropped [s]
  // Frames stamped further ahead of this host's clock are dropped without entering the
  // per-camera order (one such stamp would otherwise make every later frame "older") [s].
  double max_frame_lead_s = 0.5;
  bool publish_tentative = false;  // also publish tracks not yet confirmed
};

// Reads the node's own keys (not heartbeat_period_s / dds: the skeleton's); the pipeline's
// through perception::read_perception_params, the class table through
// perception::load_class_table (libs/perception params_yaml.hpp).
PerceptionSettings read_settings(config::Reader& r, const std::string& fallback_root);

}  // namespace helmsman::perception_service
