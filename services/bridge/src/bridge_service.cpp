#include "bridge_service.hpp"

#include <spdlog/spdlog.h>

#include "helmsman/bus/serialized.hpp"

namespace helmsman::bridge_service {

void BridgeService::activate(node::Context& ctx) {
  context_ = &ctx;
  const auto channels = select_channels(ctx.bus.contract(), settings_);
  server_.emplace(LiveOptions{settings_.bind_address, settings_.port, settings_.max_pending_bytes},
                  channels, std::string(bus::idl_text()));
  std::vector<const contract::Topic*> tapped;
  std::vector<std::uint32_t> ids;
  for (const auto& c : channels) {
    tapped.push_back(&ctx.bus.contract().topic(c.topic));
    ids.push_back(c.id);
  }
  wire_.emplace(
      ctx, "bridge", tapped,
      [this, ids](std::size_t i, const bus::SerializedSample& s, const bus::SampleMeta& m) {
        server_->publish(ids[i], m.reception_timestamp_ns, s.bytes);
      });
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
  wire_.reset();  // no sample arrives while the server stops
  server_.reset();
}

}  // namespace helmsman::bridge_service
