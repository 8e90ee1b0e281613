#include "settings.hpp"

namespace helmsman::perception_service {
namespace {

using config::Reader;

perception::CameraExtrinsics read_mount(Reader& c) {
  perception::CameraExtrinsics m;
  m.position_body_m.x() = c.number_or("x_m", m.position_body_m.x());
  m.position_body_m.y() = c.number_or("y_m", m.position_body_m.y());
  m.position_body_m.z() = c.number_or("z_m", m.position_body_m.z(), {-100.0, -1e-3});
  m.yaw_rad = c.number_or("yaw_rad", m.yaw_rad, {-7.0, 7.0});
  m.pitch_rad = c.number_or("pitch_rad", m.pitch_rad, {-1.6, 1.6});
  c.finish();
  return m;
}

}  // namespace

PerceptionSettings read_settings(Reader& r, const std::string& fallback_root) {
  PerceptionSettings s;
  s.classes_file = r.existing_file("classes_file", "config/vessels/classes.yaml", fallback_root);
  if (auto p = r.child_if("pipeline")) s.pipeline = perception::read_perception_params(*p);
  // One table for both users: the clustering LUT and the detector's colour classifier.
  s.pipeline.classes = perception::load_class_table(s.classes_file);
  s.pipeline.detector.classes = s.pipeline.classes;
  s.pose_source = r.choice_or("camera_pose", "frame", {"frame", "vessel_state"}) == "frame"
                      ? PoseSource::kFrame
                      : PoseSource::kVesselState;
  s.vessel_id = r.text_or("vessel_id", s.vessel_id);
  if (auto m = r.child_if("camera_mount")) s.mount = read_mount(*m);
  s.state_timeout_s = r.number_or("state_timeout_s", s.state_timeout_s, {0.01, 60.0});
  s.max_frame_age_s = r.number_or("max_frame_age_s", s.max_frame_age_s, {0.01, 3600.0});
  s.max_frame_lead_s = r.number_or("max_frame_lead_s", s.max_frame_lead_s, {0.0, 60.0});
  s.publish_tentative = r.boolean_or("publish_tentative", s.publish_tentative);
  return s;
}

}  // namespace helmsman::perception_service
