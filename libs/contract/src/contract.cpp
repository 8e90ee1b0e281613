#include "helmsman/contract/contract.hpp"

#include <algorithm>
#include <stdexcept>

#include "helmsman/config/reader.hpp"

namespace helmsman::contract {
namespace {

using config::Reader;

Reliability read_reliability(Reader& r, Reliability fallback) {
  if (!r.has("reliability")) return fallback;
  return r.choice("reliability", {"reliable", "best_effort"}) == "reliable"
             ? Reliability::kReliable
             : Reliability::kBestEffort;
}

Durability read_durability(Reader& r, Durability fallback) {
  if (!r.has("durability")) return fallback;
  return r.choice("durability", {"volatile", "transient_local"}) == "volatile"
             ? Durability::kVolatile
             : Durability::kTransientLocal;
}

Liveliness read_liveliness(Reader& r, Liveliness fallback) {
  if (!r.has("liveliness")) return fallback;
  auto k = r.choice("liveliness", {"automatic", "manual_by_participant", "manual_by_topic"});
  if (k == "automatic") return Liveliness::kAutomatic;
  return k == "manual_by_participant" ? Liveliness::kManualByParticipant
                                      : Liveliness::kManualByTopic;
}

// Reads the QoS keys present in `r` on top of `base`, so overrides name only what differs.
Qos read_qos(Reader& r, const Qos& base) {
  Qos q = base;
  q.reliability = read_reliability(r, base.reliability);
  q.durability = read_durability(r, base.durability);
  q.history_depth = static_cast<int>(r.integer_or("history_depth", base.history_depth, 1, 10000));
  q.deadline_s = r.number_or("deadline_s", base.deadline_s, {0.0, 3600.0});
  q.lifespan_s = r.number_or("lifespan_s", base.lifespan_s, {0.0, 3600.0});
  q.liveliness = read_liveliness(r, base.liveliness);
  q.liveliness_lease_s = r.number_or("liveliness_lease_s", base.liveliness_lease_s, {0.0, 3600.0});
  r.finish();
  return q;
}

Endpoint read_endpoint(std::variant<std::string, Reader>& item, const Qos& topic_qos) {
  if (auto* name = std::get_if<std::string>(&item)) return Endpoint{*name, topic_qos};
  auto& r = std::get<Reader>(item);
  Endpoint e{r.text("service"), topic_qos};
  if (auto q = r.child_if("qos")) e.qos = read_qos(*q, topic_qos);
  r.finish();
  return e;
}

std::vector<Endpoint> read_endpoints(Reader& topic, std::string_view key, const Qos& qos,
                                     const std::vector<std::string>& services) {
  std::vector<Endpoint> out;
  for (auto& item : topic.mixed(key)) {
    Endpoint e = read_endpoint(item, qos);
    if (std::find(services.begin(), services.end(), e.service) == services.end()) {
      topic.fail(key, "unknown service '" + e.service + "' (not listed under services)");
    }
    out.push_back(std::move(e));
  }
  return out;
}

Topic read_topic(Reader& r, const std::vector<std::string>& services) {
  Topic t;
  t.name = r.text("name");
  t.type = r.text("type");
  t.description = r.text_or("description", "");
  auto q = r.child("qos");
  t.qos = read_qos(q, Qos{});
  t.publishers = read_endpoints(r, "publishers", t.qos, services);
  t.subscribers = read_endpoints(r, "subscribers", t.qos, services);
  r.finish();
  return t;
}

Contract parse_root(Reader root) {
  Contract c;
  c.version = static_cast<int>(root.integer("version", 1, 1));
  c.services = root.texts("services");
  for (auto& tr : root.children("topics")) {
    Topic t = read_topic(tr, c.services);
    if (c.find(t.name) != nullptr) tr.fail("name", "duplicate topic '" + t.name + "'");
    c.topics.push_back(std::move(t));
  }
  root.finish();
  return c;
}

const Endpoint& endpoint_of(const std::vector<Endpoint>& list, std::string_view topic,
                            std::string_view service, const char* side) {
  for (const auto& e : list) {
    if (e.service == service) return e;
  }
  throw std::out_of_range("service '" + std::string(service) + "' is not a " + side + " of '" +
                          std::string(topic) + "' in the contract");
}

// The topics on whose `side` (publishers or subscribers) the service has an endpoint, once
// per endpoint.
std::vector<const Topic*> topics_with(const std::vector<Topic>& topics,
                                      std::vector<Endpoint> Topic::*side,
                                      std::string_view service) {
  std::vector<const Topic*> out;
  for (const auto& t : topics) {
    for (const auto& e : t.*side) {
      if (e.service == service) out.push_back(&t);
    }
  }
  return out;
}

}  // namespace

bool valid_vessel_id(std::string_view id) {
  auto letter = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (id.empty() || !letter(id.front())) return false;
  return std::all_of(id.begin(), id.end(),
                     [&](char c) { return letter(c) || (c >= '0' && c <= '9'); });
}

std::string resolve_name(std::string_view topic, std::string_view vessel_id) {
  std::string out(topic);
  const auto at = out.find(kVesselIdPlaceholder);
  if (at != std::string::npos) out.replace(at, kVesselIdPlaceholder.size(), vessel_id);
  return out;
}

bool name_matches(std::string_view topic, std::string_view dds_name) {
  const auto at = topic.find(kVesselIdPlaceholder);
  if (at == std::string_view::npos) return topic == dds_name;
  const auto head = topic.substr(0, at), tail = topic.substr(at + kVesselIdPlaceholder.size());
  if (dds_name.size() <= head.size() + tail.size() || !dds_name.starts_with(head) ||
      !dds_name.ends_with(tail)) {
    return false;
  }
  return valid_vessel_id(dds_name.substr(head.size(), dds_name.size() - head.size() - tail.size()));
}

const Topic* Contract::match(std::string_view dds_name) const {
  for (const auto& t : topics) {
    if (name_matches(t.name, dds_name)) return &t;
  }
  return nullptr;
}

const Topic* Contract::find(std::string_view name) const {
  for (const auto& t : topics) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

const Topic& Contract::topic(std::string_view name) const {
  if (const Topic* t = find(name)) return *t;
  throw std::out_of_range("topic '" + std::string(name) + "' is not in the contract");
}

const Qos& Contract::writer_qos(std::string_view t, std::string_view service) const {
  return endpoint_of(topic(t).publishers, t, service, "publisher").qos;
}

const Qos& Contract::reader_qos(std::string_view t, std::string_view service) const {
  return endpoint_of(topic(t).subscribers, t, service, "subscriber").qos;
}

std::vector<const Topic*> Contract::published_by(std::string_view service) const {
  return topics_with(topics, &Topic::publishers, service);
}

std::vector<const Topic*> Contract::subscribed_by(std::string_view service) const {
  return topics_with(topics, &Topic::subscribers, service);
}

std::vector<const Topic*> Contract::observed_by(std::string_view service,
                                                const std::vector<std::string>& listed,
                                                bool camera) const {
  const auto offered = subscribed_by(service);
  std::vector<const Topic*> out;
  for (const auto& name : listed) {
    const auto it = std::find_if(offered.begin(), offered.end(),
                                 [&](const Topic* t) { return t->name == name; });
    if (it == offered.end()) {
      throw std::invalid_argument(std::string(service) + ": topic '" + name +
                                  "' is not among the contract's topics of the " +
                                  std::string(service));
    }
    out.push_back(*it);
  }
  if (!listed.empty()) return out;
  for (const auto* t : offered) {
    if (t->name != "helmsman/camera_frame" || camera) out.push_back(t);
  }
  return out;
}

Contract parse(std::string_view yaml, const std::string& source_name) {
  return parse_root(Reader::from_string(yaml, source_name));
}

Contract load_file(const std::string& path) { return parse_root(Reader::load_file(path)); }

const Contract& embedded() {
  static const Contract c = parse(embedded_contract_text(), "idl/topics.yaml (embedded)");
  return c;
}

}  // namespace helmsman::contract
