#pragma once
// helmsman-bridge's settings and the channels it offers: the contract topics it subscribes
// (all, or the configured ones), numbered 1..N in contract order.
#include <cstdint>
#include <string>
#include <vector>

#include "helmsman/config/reader.hpp"
#include "helmsman/contract/contract.hpp"
#include "protocol.hpp"

namespace helmsman::bridge_service {

struct BridgeSettings {
  std::string bind_address = "127.0.0.1";  // loopback: no live view off the host by default
  int port = 8765;                         // Foxglove's default port
  std::vector<std::string> topics;         // empty: every topic of the bridge (camera if `camera`)
  bool camera = false;
  // A client whose unsent data exceeds this misses messages until it catches up.
  std::uint64_t max_pending_bytes = 8u << 20;
};

// Reads and validates the bridge's keys (config::ConfigError on bad values).
BridgeSettings read_settings(config::Reader& config);

// The channels to offer; throws std::invalid_argument on a topic the contract does not
// list the bridge on.
std::vector<Channel> select_channels(const contract::Contract& contract,
                                     const BridgeSettings& settings);

}  // namespace helmsman::bridge_service
