#include "protocol.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace helmsman::bridge_service {
namespace {

using nlohmann::json;

std::string error(std::string_view message) { return status(StatusLevel::kError, message); }

// A JSON number that is a whole uint32 (ids in the protocol).
bool as_id(const json& value, std::uint32_t& out) {
  if (!value.is_number_unsigned()) return false;
  const auto v = value.get<std::uint64_t>();
  if (v > UINT32_MAX) return false;
  out = static_cast<std::uint32_t>(v);
  return true;
}

template <class T>
void put_le(std::vector<std::uint8_t>& out, T value) {
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
  }
}

}  // namespace

std::string server_info(std::string_view name, std::string_view session_id) {
  return json{{"op", "serverInfo"},
              {"name", name},
              {"capabilities", json::array()},
              {"supportedEncodings", json::array()},
              {"metadata", json::object()},
              {"sessionId", session_id}}
      .dump();
}

std::string advertise(const std::vector<Channel>& channels) {
  json list = json::array();
  for (const auto& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", "cdr"},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", "omgidl"}});
  }
  return json{{"op", "advertise"}, {"channels", std::move(list)}}.dump();
}

std::string status(StatusLevel level, std::string_view message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump(
      -1, ' ', false, json::error_handler_t::replace);
}

std::vector<std::uint8_t> message_data(std::uint32_t subscription_id, std::uint64_t log_time_ns,
                                       const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> out;
  out.reserve(1 + 4 + 8 + payload.size());
  out.push_back(0x01);
  put_le(out, subscription_id);
  put_le(out, log_time_ns);
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

ClientSubscriptions::ClientSubscriptions(const std::vector<Channel>& channels) {
  for (const auto& c : channels) channel_ids_.push_back(c.id);
}

std::vector<std::string> ClientSubscriptions::handle_text(std::string_view text) {
  const json message = json::parse(text, nullptr, false);
  if (message.is_discarded()) return {error("malformed JSON")};
  if (!message.is_object() || !message.contains("op") || !message["op"].is_string()) {
    return {error("a client message is a JSON object with a string \"op\"")};
  }
  const std::string op = message["op"].get<std::string>();
  if (op == "subscribe") return subscribe(message.value("subscriptions", json()));
  if (op == "unsubscribe") return unsubscribe(message.value("subscriptionIds", json()));
  return {error("unsupported op \"" + op + "\" (this server takes subscribe and unsubscribe)")};
}

std::vector<std::string> ClientSubscriptions::handle_binary() const {
  return {
      error("binary client messages need the clientPublish capability, which this server "
            "does not offer")};
}

std::vector<std::string> ClientSubscriptions::subscribe(const json& subscriptions) {
  if (!subscriptions.is_array()) return {error("subscribe: \"subscriptions\" must be an array")};
  std::vector<std::string> replies;
  for (const auto& s : subscriptions) {
    std::uint32_t id = 0;
    std::uint32_t channel = 0;
    if (!s.is_object() || !as_id(s.value("id", json()), id) ||
        !as_id(s.value("channelId", json()), channel)) {
      replies.push_back(error("subscribe: each subscription needs whole-number id and channelId"));
    } else if (std::find(channel_ids_.begin(), channel_ids_.end(), channel) == channel_ids_.end()) {
      replies.push_back(error("subscribe: unknown channel id " + std::to_string(channel)));
    } else if (by_subscription_.contains(id)) {
      replies.push_back(error("subscribe: subscription id " + std::to_string(id) + " is in use"));
    } else if (!subscriptions_of(channel).empty()) {
      replies.push_back(
          error("subscribe: already subscribed to channel " + std::to_string(channel)));
    } else {
      by_subscription_[id] = channel;
    }
  }
  return replies;
}

std::vector<std::string> ClientSubscriptions::unsubscribe(const json& subscription_ids) {
  if (!subscription_ids.is_array()) {
    return {error("unsubscribe: \"subscriptionIds\" must be an array")};
  }
  std::vector<std::string> replies;
  for (const auto& v : subscription_ids) {
    std::uint32_t id = 0;
    if (!as_id(v, id)) {
      replies.push_back(error("unsubscribe: subscription ids are whole numbers"));
    } else if (by_subscription_.erase(id) == 0) {
      replies.push_back(
          status(StatusLevel::kWarning, "unsubscribe: no subscription " + std::to_string(id)));
    }
  }
  return replies;
}

std::vector<std::uint32_t> ClientSubscriptions::subscriptions_of(std::uint32_t channel_id) const {
  std::vector<std::uint32_t> out;
  for (const auto& [subscription, channel] : by_subscription_) {
    if (channel == channel_id) out.push_back(subscription);
  }
  return out;
}

}  // namespace helmsman::bridge_service
