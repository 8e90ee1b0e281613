#pragma once
// The Foxglove WebSocket protocol (subprotocol foxglove.websocket.v1), server side: the JSON
// messages the server sends, the binary message-data frame, and one client's subscription
// table fed by the client's JSON operations. Pure: the bridge's I/O hands it text and bytes.
// C++17 on purpose: the websocketpp translation unit (live_server.cpp) is built as C++17.
#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace helmsman::bridge_service {

inline constexpr std::string_view kSubprotocol = "foxglove.websocket.v1";

// A topic offered to clients: CDR messages, its type in the omgidl schema text.
struct Channel {
  std::uint32_t id = 0;
  std::string topic;        // "helmsman/vessel_state"
  std::string schema_name;  // "helmsman::msg::VesselState"
  std::string_view schema;  // omgidl text holding the type; static storage (compiled-in IDL)
};

enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

// {"op":"serverInfo",...}: no optional capabilities (clients only subscribe).
std::string server_info(std::string_view name, std::string_view session_id);
// {"op":"advertise","channels":[...]}: every channel with encoding cdr and its IDL text as
// its omgidl schema.
std::string advertise(const std::vector<Channel>& channels);
std::string status(StatusLevel level, std::string_view message);

// Binary message data: opcode 0x01, uint32 subscription id, uint64 log time [ns], payload
// (the CDR bytes with their encapsulation header), integers little-endian.
std::vector<std::uint8_t> message_data(std::uint32_t subscription_id, std::uint64_t log_time_ns,
                                       const std::vector<std::uint8_t>& payload);

// One client's subscriptions (subscription id -> channel id), changed by its JSON
// operations; anything it cannot apply comes back as status messages for that client.
class ClientSubscriptions {
 public:
  explicit ClientSubscriptions(const std::vector<Channel>& channels);

  // Applies one text frame; returns the status messages to send back (empty: all applied).
  std::vector<std::string> handle_text(std::string_view text);
  // A binary frame from the client: this server takes none (no clientPublish capability).
  std::vector<std::string> handle_binary() const;

  // The client's subscription ids on a channel (at most one).
  std::vector<std::uint32_t> subscriptions_of(std::uint32_t channel_id) const;
  std::size_t size() const { return by_subscription_.size(); }

 private:
  std::vector<std::string> subscribe(const nlohmann::json& subscriptions);
  std::vector<std::string> unsubscribe(const nlohmann::json& subscription_ids);

  std::vector<std::uint32_t> channel_ids_;
  std::map<std::uint32_t, std::uint32_t> by_subscription_;  // subscription -> channel
};

}  // namespace helmsman::bridge_service
