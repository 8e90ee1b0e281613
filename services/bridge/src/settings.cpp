#include "settings.hpp"

#include <stdexcept>

namespace helmsman::bridge_service {

BridgeSettings read_settings(config::Reader& c) {
  BridgeSettings s;
  s.bind_address = c.text_or("bind_address", s.bind_address);
  if (s.bind_address.empty()) c.fail("bind_address", "must not be empty");
  s.port = static_cast<int>(c.integer_or("port", s.port, 1, 65535));
  if (c.has("topics")) s.topics = c.texts("topics");
  s.camera = c.boolean_or("camera", s.camera);
  s.max_pending_bytes = static_cast<std::uint64_t>(
      c.integer_or("max_pending_bytes", static_cast<std::int64_t>(s.max_pending_bytes), 1 << 16,
                   std::int64_t{1} << 32));
  return s;
}

std::vector<Channel> select_channels(const contract::Contract& contract,
                                     const BridgeSettings& settings) {
  std::vector<Channel> out;
  for (const auto* t : contract.observed_by("bridge", settings.topics, settings.camera)) {
    out.push_back({static_cast<std::uint32_t>(out.size() + 1), t->name, t->type});
  }
  return out;
}

}  // namespace helmsman::bridge_service
