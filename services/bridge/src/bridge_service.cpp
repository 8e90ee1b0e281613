#include "bridge_service.hpp"

#include <spdlog/spdlog.h>

#include "helmsman/bus/serialized.hpp"

namespace helmsman::bridge_service {

void BridgeService::activate(node::Context& ctx) {
  context_ = &ctx;
  const auto channels = select_channels(ctx.bus.contract(), settings_);
  server_.emplace(LiveOptions{settings_.bind_address, settings_.port, settings_.max_pending_bytes},
                  channels, std::string(bus::idl_text()));
  wire_.emplace(ctx.bus_config, ctx.bus.contract(), "bridge", [&ctx](const bus::Event& e) {
    if (bus::is_fault(e.kind)) {
      ctx.diagnostics.report(std::string("dds_") + bus::to_string(e.kind), node::Level::kWarn,
                             e.topic + ": " + e.detail);
    }
  });
  for (const auto& c : channels) {
    readers_.push_back(wire_->serialized_reader(
        c.topic, [this, id = c.id](const bus::SerializedSample& s, const bus::SampleMeta& m) {
          server_->publish(id, m.reception_timestamp_ns, s.bytes);
        }));
  }
  spdlog::info("live view of {} topics on ws://{}:{} (foxglove.websocket.v1)", channels.size(),
               settings_.bind_address, settings_.port);
}

void BridgeService::step(std::int64_t now_ns) {
  if (now_ns < next_report_ns_) return;
  next_report_ns_ = now_ns + 5'000'000'000LL;
  const LiveStats s = server_->stats();
  context_->diagnostics.report("clients", node::Level::kOk,
                               std::to_string(s.clients) + " client(s), " + std::to_string(s.sent) +
                                   " sent, " + std::to_string(s.dropped) + " dropped");
  if (s.rejected > 0) {
    context_->diagnostics.report("client_errors", node::Level::kWarn,
                                 std::to_string(s.rejected) + " client message(s) rejected");
  }
}

void BridgeService::deactivate() {
  readers_.clear();  // no sample arrives while the server stops
  wire_.reset();
  server_.reset();
}

}  // namespace helmsman::bridge_service
