#pragma once
// helmsman-bridge: the live view. A Foxglove WebSocket server (foxglove.websocket.v1) that
// advertises the contract topics with the build's IDL as omgidl schemas and forwards each
// sample to subscribed clients as the CDR bytes on the wire (no decoding, no re-encoding).
#include <optional>
#include <vector>

#include "helmsman/node/service.hpp"
#include "helmsman/node/wire_tap.hpp"
#include "live_server.hpp"
#include "settings.hpp"

namespace helmsman::bridge_service {

class BridgeService final : public node::Service {
 public:
  std::string_view name() const override { return "bridge"; }
  void configure(config::Reader& config) override { settings_ = read_settings(config); }
  void activate(node::Context& context) override;
  double step_period_s() const override { return 1.0; }
  void step(std::int64_t now_ns) override;
  void deactivate() override;

 private:
  BridgeSettings settings_;
  node::Context* context_ = nullptr;
  std::optional<LiveServer> server_;
  std::optional<node::WireTap> wire_;
  std::int64_t next_report_ns_ = 0;
};

}  // namespace helmsman::bridge_service
