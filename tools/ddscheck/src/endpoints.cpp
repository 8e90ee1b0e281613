// endpoints: discover the endpoints of a running service through the DDS built-in topics
// (DCPSPublication / DCPSSubscription) and check topic name, type name and QoS against the
// contract entry of that service.
#include <algorithm>
#include <iostream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "checks.hpp"
#include "cyclone.hpp"

namespace helmsman::ddscheck {
namespace {

struct Found {
  std::string guid, topic, type;
  bool writer = false;
  contract::Qos qos;
  std::vector<std::string> problems;
};

void compare_qos(const contract::Qos& want, const contract::Qos& got, bool writer,
                 std::vector<std::string>& problems) {
  auto check = [&](bool same, const std::string& what) {
    if (!same) problems.push_back(what);
  };
  check(want.reliability == got.reliability,
        "reliability " + to_string(got.reliability) + ", contract " + to_string(want.reliability));
  check(want.durability == got.durability,
        "durability " + to_string(got.durability) + ", contract " + to_string(want.durability));
  check(std::abs(want.deadline_s - got.deadline_s) < 1e-6,
        "deadline " + std::to_string(got.deadline_s) + " s, contract " +
            std::to_string(want.deadline_s));
  // Lifespan is a writer policy; readers do not announce it.
  if (writer) {
    check(std::abs(want.lifespan_s - got.lifespan_s) < 1e-6,
          "lifespan " + std::to_string(got.lifespan_s) + " s, contract " +
              std::to_string(want.lifespan_s));
  }
  check(want.liveliness == got.liveliness, "liveliness kind " + to_string(got.liveliness) +
                                               ", contract " + to_string(want.liveliness));
  check(std::abs(want.liveliness_lease_s - got.liveliness_lease_s) < 1e-6,
        "liveliness lease " + std::to_string(got.liveliness_lease_s) + " s, contract " +
            std::to_string(want.liveliness_lease_s));
}

void check_against_contract(const contract::Contract& c, const std::string& service, Found& f) {
  const auto* t = c.match(f.topic);  // rt/<VESSEL_ID>/... matches rt/{vessel_id}/...
  if (t == nullptr) {
    f.problems.push_back("topic not in the contract");
    return;
  }
  if (f.type != t->type) f.problems.push_back("type " + f.type + ", contract " + t->type);
  try {
    const auto& want = f.writer ? c.writer_qos(t->name, service) : c.reader_qos(t->name, service);
    compare_qos(want, f.qos, f.writer, f.problems);
  } catch (const std::out_of_range& e) {
    f.problems.push_back(e.what());
  }
}

void take_batch(void* const* samples, const dds_sample_info_t* infos, int n, bool writer,
                const std::string& self, std::map<std::string, Found>& found) {
  for (int i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
    if (cyclone::guid_string(e->participant_key) == self) continue;
    Found f;
    f.guid = cyclone::guid_string(e->key);
    f.topic = e->topic_name;
    f.type = e->type_name;
    f.writer = writer;
    f.qos = cyclone::from_cyclone(e->qos);
    found[f.guid] = std::move(f);
  }
}

// Records remote endpoints only: our own built-in readers show up in the same topics.
// Takes in batches until none is left (one read of 16 saw at most 16 endpoints: the bridge
// and the recorder have more).
void collect(dds_entity_t reader, bool writer, const std::string& self,
             std::map<std::string, Found>& found) {
  constexpr int kBatch = 16;
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  int n = 0;
  while ((n = dds_take(reader, samples, infos, kBatch, kBatch)) > 0) {
    take_batch(samples, infos, n, writer, self, found);
    dds_return_loan(reader, samples, n);
    std::fill(std::begin(samples), std::end(samples), nullptr);
  }
}

// The endpoints the contract lists for `service` that were not discovered: "writer TOPIC"
// or "reader TOPIC".
std::vector<std::string> missing_endpoints(const contract::Contract& c, const std::string& service,
                                           const std::map<std::string, Found>& found) {
  auto discovered = [&](const std::string& topic, bool writer) {
    for (const auto& [guid, f] : found) {
      if (contract::name_matches(topic, f.topic) && f.writer == writer) return true;
    }
    return false;
  };
  std::vector<std::string> missing;
  for (const auto* t : c.published_by(service)) {
    if (!discovered(t->name, true)) missing.push_back("writer " + t->name);
  }
  for (const auto* t : c.subscribed_by(service)) {
    if (!discovered(t->name, false)) missing.push_back("reader " + t->name);
  }
  return missing;
}

}  // namespace

int run_endpoints(const contract::Contract& c, int domain, const std::string& service,
                  const EndpointCheck& check, bool json) {
  std::string error;
  if (!cyclone::create_loopback_domain(domain, error)) {
    std::cerr << "ddscheck: " << error << "\n";
    return 1;
  }
  dds_entity_t p = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
  dds_entity_t pubs = dds_create_reader(p, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  dds_entity_t subs = dds_create_reader(p, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr);
  if (p < 0 || pubs < 0 || subs < 0) {
    std::cerr << "ddscheck: cannot read the built-in topics\n";
    return 1;
  }
  dds_guid_t own{};
  dds_get_guid(p, &own);
  const std::string self = cyclone::guid_string(own);
  std::map<std::string, Found> found;
  const dds_time_t end = dds_time() + static_cast<dds_duration_t>(check.duration_s * 1e9);
  while (!stop_requested() && dds_time() < end) {
    collect(pubs, true, self, found);
    collect(subs, false, self, found);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  dds_delete(p);

  int bad = 0;
  nlohmann::json list = nlohmann::json::array();
  for (auto& [guid, f] : found) {
    check_against_contract(c, service, f);
    bad += f.problems.empty() ? 0 : 1;
    std::cerr << (f.problems.empty() ? "ok   " : "FAIL ") << (f.writer ? "writer " : "reader ")
              << f.topic << " [" << f.type << "]";
    for (const auto& p2 : f.problems) std::cerr << "; " << p2;
    std::cerr << "\n";
    list.push_back(
        {{"topic", f.topic}, {"type", f.type}, {"writer", f.writer}, {"problems", f.problems}});
  }
  const int total = static_cast<int>(found.size());
  const auto missing =
      total > 0 ? missing_endpoints(c, service, found) : std::vector<std::string>{};
  for (const auto& m : missing) {
    std::cerr << (check.require_listed ? "MISS " : "note ") << m
              << ": in the contract, not discovered\n";
  }
  const bool nothing = total == 0;
  const bool enough = total >= check.min_endpoints && (missing.empty() || !check.require_listed);
  const bool ok = !nothing && bad == 0 && enough;
  std::cerr << "ddscheck: " << total << " endpoints of '" << service << "', " << bad
            << " not matching the contract, " << missing.size() << " of the contract's missing"
            << (nothing ? ": nothing discovered" : "")
            << (!nothing && total < check.min_endpoints ? ", fewer than expected" : "") << "\n";
  if (json) {
    std::cout << nlohmann::json{{"service", service}, {"discovered", total}, {"endpoints", list},
                                {"mismatches", bad},  {"missing", missing},  {"ok", ok}}
                     .dump()
              << "\n";
  }
  if (nothing) return kExitNothingDiscovered;
  return ok ? 0 : 1;
}

}  // namespace helmsman::ddscheck
