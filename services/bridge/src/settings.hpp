#pragma once
// helmsman-bridge's settings and the channels it offers: the contract topics it subscribes
// (all, or the configured ones), numbered 1..N in contract order, then the live view's own
// /scene (foxglove.SceneUpdate) and /location (foxglove.LocationFix).
#include <cstdint>
#include <string>
#include <vector>

#include "helmsman/config/reader.hpp"
#include "helmsman/contract/contract.hpp"
#include "helmsman/vessel_io/local_frame.hpp"
#include "protocol.hpp"
#include "scene.hpp"

namespace helmsman::bridge_service {

inline constexpr std::string_view kSceneTopic = "/scene";
inline constexpr std::string_view kLocationTopic = "/location";

struct BridgeSettings {
  std::string bind_address = "127.0.0.1";  // loopback: no live view off the host by default
  int port = 8765;                         // Foxglove's default port
  std::vector<std::string> topics;         // empty: every topic of the bridge (camera if `camera`)
  bool camera = false;
  // A client whose unsent data exceeds this misses messages until it catches up.
  std::uint64_t max_pending_bytes = 8u << 20;
  double scene_rate_hz = 5.0;       // /scene, /location and the dashboard's /state [Hz]
  std::size_t track_points = 2000;  // own-ship track kept, one point per 0.1 m travelled
  HullSize hull;                    // the own ship as drawn
  vessel_io::Datum datum;           // WGS84 of NED x = y = 0 (the simulator's or gateway's)
  std::string web_dir;              // the dashboard's files (index.html and what it loads)
};

// Reads and validates the bridge's keys (config::ConfigError on bad values); a relative
// web_index is looked up as config files are, then under source_root.
BridgeSettings read_settings(config::Reader& config, const std::string& source_root = "");

// The contract channels to offer, each with contract_schema (the build's message IDL) as its
// schema; throws std::invalid_argument on a topic the contract does not list the bridge on.
std::vector<Channel> select_channels(const contract::Contract& contract,
                                     const BridgeSettings& settings,
                                     std::string_view contract_schema);
// /scene and /location, numbered first_id and first_id + 1, with the Foxglove IDL.
std::vector<Channel> scene_channels(std::uint32_t first_id);

}  // namespace helmsman::bridge_service
