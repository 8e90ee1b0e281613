// echo: read every contract topic in one domain with Cyclone's own generated types and
// write each sample back unchanged on the same topic in another domain. A Fast DDS peer that
// compares what it sent (domain A) with what comes back (domain B) proves both directions:
// Fast DDS writer -> Cyclone reader and Cyclone writer -> Fast DDS reader.
#include <atomic>
#include <csignal>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "checks.hpp"
#include "cyclone.hpp"

namespace helmsman::ddscheck {
namespace {

struct Route {
  std::string topic;
  dds_entity_t reader = 0;
  dds_entity_t writer = 0;
  long echoed = 0;
};

bool open_route(const contract::Topic& t, dds_entity_t from, dds_entity_t to, Route& r,
                std::string& error) {
  const auto* desc = cyclone::descriptor(t.type);
  if (desc == nullptr) {
    error = "no Cyclone type for " + t.type;
    return false;
  }
  // The Tito Neri's ROS 2 topics under the lab's example VESSEL_ID.
  const std::string name = contract::resolve_name(t.name, contract::kLabVesselId);
  dds_entity_t tf = dds_create_topic(from, desc, name.c_str(), nullptr, nullptr);
  dds_entity_t tt = dds_create_topic(to, desc, name.c_str(), nullptr, nullptr);
  if (tf < 0 || tt < 0) {
    error = "cannot create topic " + name + ": " + dds_strretcode(tf < 0 ? tf : tt);
    return false;
  }
  auto rq = cyclone::to_cyclone(t.subscribers.front().qos);
  auto wq = cyclone::to_cyclone(t.publishers.front().qos);
  r.topic = name;
  r.reader = dds_create_reader(from, tf, rq.get(), nullptr);
  r.writer = dds_create_writer(to, tt, wq.get(), nullptr);
  if (r.reader < 0 || r.writer < 0) {
    error = "cannot create endpoints on " + t.name;
    return false;
  }
  return true;
}

// Takes everything available on the route (loaned samples) and writes it out again.
void forward(Route& r) {
  void* samples[8] = {};
  dds_sample_info_t infos[8];
  int n = 0;
  while ((n = dds_take(r.reader, samples, infos, 8, 8)) > 0) {
    for (int i = 0; i < n; ++i) {
      if (infos[i].valid_data && dds_write(r.writer, samples[i]) == DDS_RETCODE_OK) ++r.echoed;
    }
    dds_return_loan(r.reader, samples, n);
  }
}

}  // namespace

int run_echo(const contract::Contract& c, int from_domain, int to_domain, double duration_s,
             bool json) {
  std::string error;
  if (!cyclone::create_loopback_domain(from_domain, error) ||
      !cyclone::create_loopback_domain(to_domain, error)) {
    std::cerr << "ddscheck: " << error << "\n";
    return 1;
  }
  dds_entity_t from =
      dds_create_participant(static_cast<dds_domainid_t>(from_domain), nullptr, nullptr);
  dds_entity_t to =
      dds_create_participant(static_cast<dds_domainid_t>(to_domain), nullptr, nullptr);
  if (from < 0 || to < 0) {
    std::cerr << "ddscheck: cannot create Cyclone participants\n";
    return 1;
  }
  std::vector<Route> routes(c.topics.size());
  dds_entity_t ws = dds_create_waitset(from);
  for (std::size_t i = 0; i < c.topics.size(); ++i) {
    if (!open_route(c.topics[i], from, to, routes[i], error)) {
      std::cerr << "ddscheck: " << error << "\n";
      return 1;
    }
    dds_set_status_mask(routes[i].reader, DDS_DATA_AVAILABLE_STATUS);
    dds_waitset_attach(ws, routes[i].reader, static_cast<dds_attach_t>(i));
  }
  std::cerr << "ddscheck: echoing " << routes.size() << " topics from domain " << from_domain
            << " to " << to_domain << "\n";
  const dds_time_t end = dds_time() + static_cast<dds_duration_t>(duration_s * 1e9);
  while (!stop_requested() && (duration_s <= 0 || dds_time() < end)) {
    dds_attach_t triggered[16];
    dds_waitset_wait(ws, triggered, 16, DDS_MSECS(100));
    for (auto& r : routes) forward(r);
  }
  nlohmann::json out;
  for (const auto& r : routes) out["echoed"][r.topic] = r.echoed;
  if (json) std::cout << out.dump() << "\n";
  dds_delete(from);
  dds_delete(to);
  return 0;
}

}  // namespace helmsman::ddscheck
