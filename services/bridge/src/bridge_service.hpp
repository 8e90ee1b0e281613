#pragma once
// helmsman-bridge: the live view. A Foxglove WebSocket server (foxglove.websocket.v1) that
// advertises the contract topics with the build's IDL as omgidl schemas and forwards each
// sample to subscribed clients as the CDR bytes on the wire (no decoding, no re-encoding);
// at scene_rate_hz it also publishes /scene (foxglove.SceneUpdate) and /location
// (foxglove.LocationFix) and the dashboard's /state, all from a LivePicture fed by typed
// readers of the state, obstacles, mission, trajectory, control and service status.
#include <mutex>
#include <optional>
#include <vector>

#include "helmsman/bus/types.hpp"
#include "helmsman/node/service.hpp"
#include "helmsman/node/wire_tap.hpp"
#include "helmsman/vessel_io/local_frame.hpp"
#include "live_picture.hpp"
#include "live_server.hpp"
#include "settings.hpp"

namespace helmsman::bridge_service {

class BridgeService final : public node::Service {
 public:
  std::string_view name() const override { return "bridge"; }
  void configure(config::Reader& config) override;
  void activate(node::Context& context) override;
  double step_period_s() const override { return 1.0 / settings_.scene_rate_hz; }
  void step(std::int64_t now_ns) override;
  void deactivate() override;

 private:
  void open_picture_readers(node::Context& ctx);
  void publish_scene(std::int64_t now_ns);
  void report(std::int64_t steady_ns);
  // Runs f on the picture under its lock; a refused sample (nullopt) is counted.
  template <class T, class F>
  void update(const std::optional<T>& value, F f);

  BridgeSettings settings_;
  node::Context* context_ = nullptr;
  std::optional<vessel_io::LocalFrame> frame_;
  std::uint32_t scene_channel_ = 0;
  std::optional<LiveServer> server_;
  std::optional<node::WireTap> wire_;

  std::mutex picture_mutex_;
  std::optional<LivePicture> picture_;  // under picture_mutex_
  std::uint64_t refused_ = 0;           // under picture_mutex_

  std::optional<bus::Reader<msg::VesselState>> state_reader_;
  std::optional<bus::Reader<msg::ObstacleList>> obstacles_reader_;
  std::optional<bus::Reader<msg::Mission>> mission_reader_;
  std::optional<bus::Reader<msg::Trajectory>> trajectory_reader_;
  std::optional<bus::Reader<msg::ControlStatus>> control_reader_;
  std::optional<bus::Reader<msg::ServiceStatus>> status_reader_;
  std::int64_t next_report_ns_ = 0;
};

}  // namespace helmsman::bridge_service
