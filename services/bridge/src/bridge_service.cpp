#include "bridge_service.hpp"

#include <spdlog/spdlog.h>

#include "convert.hpp"
#include "dashboard.hpp"
#include "foxglove_cdr.hpp"
#include "helmsman/bus/serialized.hpp"

namespace helmsman::bridge_service {

void BridgeService::configure(config::Reader& config) {
  settings_ = read_settings(config, HELMSMAN_SOURCE_DIR);
  if (!vessel_io::valid_datum(settings_.datum)) config.fail("datum", "not a valid WGS84 datum");
}

void BridgeService::activate(node::Context& ctx) {
  context_ = &ctx;
  frame_.emplace(settings_.datum);
  picture_.emplace(settings_.track_points);
  auto channels = select_channels(ctx.bus.contract(), settings_, bus::idl_text());
  std::vector<const contract::Topic*> tapped;
  std::vector<std::uint32_t> ids;
  for (const auto& c : channels) {
    tapped.push_back(&ctx.bus.contract().topic(c.topic));
    ids.push_back(c.id);
  }
  scene_channel_ = static_cast<std::uint32_t>(channels.size() + 1);
  for (auto& c : scene_channels(scene_channel_)) channels.push_back(std::move(c));
  server_.emplace(LiveOptions{settings_.bind_address, settings_.port, settings_.max_pending_bytes,
                              settings_.web_dir},
                  channels);
  open_picture_readers(ctx);
  wire_.emplace(
      ctx, "bridge", tapped,
      [this, ids](std::size_t i, const bus::SerializedSample& s, const bus::SampleMeta& m) {
        server_->publish(ids[i], m.reception_timestamp_ns, s.bytes);
      });
  spdlog::info(
      "live view of {} topics on ws://{}:{} (foxglove.websocket.v1), dashboard http://{}:{}/",
      channels.size(), settings_.bind_address, settings_.port, settings_.bind_address,
      settings_.port);
}

template <class T, class F>
void BridgeService::update(const std::optional<T>& value, F f) {
  std::lock_guard lock(picture_mutex_);
  if (!value) {
    ++refused_;
    return;
  }
  f(*picture_, *value);
}

void BridgeService::open_picture_readers(node::Context& ctx) {
  state_reader_.emplace(ctx.bus.reader<msg::VesselState>(
      "helmsman/vessel_state", [this](const msg::VesselState& s, const bus::SampleMeta&) {
        if (s.vessel_id() != "own") return;  // traffic: the truth topics carry it
        update(to_own_ship(s), [](LivePicture& p, const OwnShip& o) { p.set_own_ship(o); });
      }));
  obstacles_reader_.emplace(ctx.bus.reader<msg::ObstacleList>(
      "helmsman/obstacles", [this](const msg::ObstacleList& l, const bus::SampleMeta&) {
        update(to_obstacles(l), [](LivePicture& p, auto o) { p.set_obstacles(std::move(o)); });
      }));
  mission_reader_.emplace(ctx.bus.reader<msg::Mission>(
      "helmsman/mission", [this](const msg::Mission& m, const bus::SampleMeta&) {
        update(to_mission(m), [](LivePicture& p, const MissionView& v) { p.set_mission(v); });
      }));
  trajectory_reader_.emplace(ctx.bus.reader<msg::Trajectory>(
      "helmsman/trajectory", [this](const msg::Trajectory& t, const bus::SampleMeta&) {
        update(to_plan(t), [](LivePicture& p, auto plan) { p.set_plan(std::move(plan)); });
      }));
  control_reader_.emplace(ctx.bus.reader<msg::ControlStatus>(
      "helmsman/control_status", [this](const msg::ControlStatus& c, const bus::SampleMeta&) {
        update(to_control(c), [](LivePicture& p, const ControlView& v) { p.set_control(v); });
      }));
  status_reader_.emplace(ctx.bus.reader<msg::ServiceStatus>(
      "helmsman/service_status", [this](const msg::ServiceStatus& s, const bus::SampleMeta&) {
        ServiceRow row = to_service_row(s);
        row.received_steady_ns = context_->clock.steady_ns();
        const auto verdict = mission_verdict(s);
        std::lock_guard lock(picture_mutex_);
        picture_->set_service(row);
        if (verdict) picture_->set_verdict(*verdict);
      }));
}

void BridgeService::step(std::int64_t now_ns) {
  publish_scene(now_ns);
  report(context_->clock.steady_ns());
}

// The scene, the map fix and the dashboard's state, at the scene rate (not per sample).
void BridgeService::publish_scene(std::int64_t now_ns) {
  std::vector<std::uint8_t> scene;
  std::optional<foxglove::LocationFix> fix;
  std::string state;
  {
    std::lock_guard lock(picture_mutex_);
    picture_->sample_plots(now_ns);
    scene = encode(build_scene(*picture_, settings_.hull, now_ns));
    fix = location_fix(*picture_, *frame_, 0.0);
    state = dashboard_state(*picture_, now_ns, context_->clock.steady_ns());
  }
  server_->publish(scene_channel_, now_ns, scene);
  if (fix) server_->publish(scene_channel_ + 1, now_ns, encode(*fix));
  server_->set_state(std::move(state));
}

void BridgeService::report(std::int64_t steady_ns) {
  if (steady_ns < next_report_ns_) return;
  next_report_ns_ = steady_ns + 5'000'000'000LL;
  const LiveStats s = server_->stats();
  context_->diagnostics.report("clients", node::Level::kOk,
                               std::to_string(s.clients) + " client(s), " + std::to_string(s.sent) +
                                   " sent, " + std::to_string(s.dropped) + " dropped, " +
                                   std::to_string(s.http) + " HTTP request(s)");
  if (s.rejected > 0) {
    context_->diagnostics.report("client_errors", node::Level::kWarn,
                                 std::to_string(s.rejected) + " client message(s) rejected");
  }
  std::lock_guard lock(picture_mutex_);
  if (refused_ > 0) {
    context_->diagnostics.report("refused_samples", node::Level::kWarn,
                                 std::to_string(refused_) +
                                     " sample(s) with non-finite fields "
                                     "not drawn");
  }
}

void BridgeService::deactivate() {
  wire_.reset();  // no sample arrives while the server stops
  state_reader_.reset();
  obstacles_reader_.reset();
  mission_reader_.reset();
  trajectory_reader_.reset();
  control_reader_.reset();
  status_reader_.reset();
  server_.reset();
}

}  // namespace helmsman::bridge_service
