#include "settings.hpp"

#include <filesystem>
#include <stdexcept>

#include "foxglove_cdr.hpp"
#include "helmsman/vessel_io/datum_config.hpp"

namespace helmsman::bridge_service {
namespace {

void read_hull(std::optional<config::Reader> r, HullSize& h) {
  if (!r) return;
  h.length_m = r->number_or("length_m", h.length_m, {0.1, 400.0});
  h.beam_m = r->number_or("beam_m", h.beam_m, {0.05, 100.0});
  r->finish();
}

}  // namespace

BridgeSettings read_settings(config::Reader& c, const std::string& source_root) {
  BridgeSettings s;
  s.bind_address = c.text_or("bind_address", s.bind_address);
  if (s.bind_address.empty()) c.fail("bind_address", "must not be empty");
  s.port = static_cast<int>(c.integer_or("port", s.port, 1, 65535));
  if (c.has("topics")) s.topics = c.texts("topics");
  s.camera = c.boolean_or("camera", s.camera);
  s.max_pending_bytes = static_cast<std::uint64_t>(
      c.integer_or("max_pending_bytes", static_cast<std::int64_t>(s.max_pending_bytes), 1 << 16,
                   std::int64_t{1} << 32));
  s.scene_rate_hz = c.number_or("scene_rate_hz", s.scene_rate_hz, {0.5, 30.0});
  s.track_points = static_cast<std::size_t>(
      c.integer_or("track_points", static_cast<std::int64_t>(s.track_points), 2, 100000));
  read_hull(c.child_if("own_ship"), s.hull);
  s.datum = vessel_io::read_datum(c.child_if("datum"), s.datum);
  const std::string index = c.existing_file("web_index", "web/index.html", source_root);
  s.web_dir = std::filesystem::path(index).parent_path().string();
  return s;
}

std::vector<Channel> select_channels(const contract::Contract& contract,
                                     const BridgeSettings& settings,
                                     std::string_view contract_schema) {
  std::vector<Channel> out;
  for (const auto* t : contract.observed_by("bridge", settings.topics, settings.camera)) {
    out.push_back({static_cast<std::uint32_t>(out.size() + 1), t->name, t->type, contract_schema});
  }
  return out;
}

std::vector<Channel> scene_channels(std::uint32_t first_id) {
  return {
      {first_id, std::string(kSceneTopic), "foxglove::SceneUpdate", foxglove_idl_text()},
      {first_id + 1, std::string(kLocationTopic), "foxglove::LocationFix", foxglove_idl_text()}};
}

}  // namespace helmsman::bridge_service
