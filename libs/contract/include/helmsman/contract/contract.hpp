#pragma once
// The topic contract: every topic's name, type, QoS and the services on each side.
// Pure data and rules; no DDS. Both DDS bindings build their QoS from these structs.

#include <string>
#include <string_view>
#include <vector>

namespace helmsman::contract {

enum class Reliability { kBestEffort, kReliable };
enum class Durability { kVolatile, kTransientLocal };
enum class Liveliness { kAutomatic, kManualByParticipant, kManualByTopic };

// Durations in seconds; 0 means infinite (no deadline / no lifespan / infinite lease).
struct Qos {
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  int history_depth = 1;    // keep-last depth [samples]
  double deadline_s = 0.0;  // maximum period between samples [s]
  double lifespan_s = 0.0;  // sample expiry after writing [s]
  Liveliness liveliness = Liveliness::kAutomatic;
  double liveliness_lease_s = 0.0;  // lease duration [s]

  bool operator==(const Qos&) const = default;
};

struct Endpoint {
  std::string service;
  Qos qos;
};

struct Topic {
  std::string name;
  std::string type;
  std::string description;
  Qos qos;
  std::vector<Endpoint> publishers;
  std::vector<Endpoint> subscribers;
};

// A topic name may hold the placeholder {vessel_id}: the Tito Neri's own ROS 2 topics are
// named after the lab's VESSEL_ID (ROS 2 /<VESSEL_ID>/telemetry is DDS rt/<VESSEL_ID>/telemetry).
inline constexpr std::string_view kVesselIdPlaceholder = "{vessel_id}";
inline constexpr std::string_view kLabVesselId = "RAS_TN_DB";  // the lab's example VESSEL_ID
// The DDS topic name of `topic` with the placeholder replaced by vessel_id.
std::string resolve_name(std::string_view topic, std::string_view vessel_id);
// Whether dds_name is `topic` with the placeholder replaced by some valid vessel id.
bool name_matches(std::string_view topic, std::string_view dds_name);
// A ROS 2 name segment: a letter or '_', then letters, digits and '_'.
bool valid_vessel_id(std::string_view id);

class Contract {
 public:
  int version = 0;
  std::vector<std::string> services;
  std::vector<Topic> topics;

  // Throws std::out_of_range with the name when the topic is not in the contract.
  const Topic& topic(std::string_view name) const;
  const Topic* find(std::string_view name) const;
  // The topic whose name is dds_name, or resolves to it (name_matches).
  const Topic* match(std::string_view dds_name) const;
  // QoS a given service uses on a topic (its override, else the topic's QoS). Throws
  // std::out_of_range when the service is not on that side of the topic.
  const Qos& writer_qos(std::string_view topic, std::string_view service) const;
  const Qos& reader_qos(std::string_view topic, std::string_view service) const;
  std::vector<const Topic*> published_by(std::string_view service) const;
  std::vector<const Topic*> subscribed_by(std::string_view service) const;
  // What an observer of the bus (recorder, live view) takes: the listed topics, each among
  // those the contract lists `service` on (std::invalid_argument naming it otherwise), or
  // with none listed all of them, camera frames (about 2 MB each) only when `camera`.
  std::vector<const Topic*> observed_by(std::string_view service,
                                        const std::vector<std::string>& listed, bool camera) const;
};

// Parsing validates strictly (unknown keys, bad values, unknown services, duplicate
// topics) and throws helmsman::config::ConfigError.
Contract parse(std::string_view yaml, const std::string& source_name);
Contract load_file(const std::string& path);
// The contract compiled into this binary (idl/topics.yaml at build time).
std::string_view embedded_contract_text();
const Contract& embedded();

// Reasons why a reader requesting `requested` will not match a writer offering `offered`
// (DDS request/offered rules); empty when compatible.
std::vector<std::string> incompatibilities(const Qos& offered, const Qos& requested);

std::string to_string(Reliability);
std::string to_string(Durability);
std::string to_string(Liveliness);

// The README's topic table (Markdown).
std::string markdown_table(const Contract&);

}  // namespace helmsman::contract
