#include <sstream>

#include "helmsman/contract/contract.hpp"

namespace helmsman::contract {
namespace {

std::string seconds_or_dash(double s) {
  if (s == 0.0) return "-";
  std::ostringstream o;
  o << s;
  return o.str();
}

// "control, monitor (best_effort)": overrides are shown where they differ.
std::string endpoints(const std::vector<Endpoint>& list, const Qos& topic_qos) {
  std::string out;
  for (const auto& e : list) {
    if (!out.empty()) out += ", ";
    out += e.service;
    if (!(e.qos == topic_qos)) {
      std::string diff;
      if (e.qos.reliability != topic_qos.reliability) diff += to_string(e.qos.reliability);
      if (e.qos.durability != topic_qos.durability) {
        diff += (diff.empty() ? "" : ", ") + to_string(e.qos.durability);
      }
      out += " (" + (diff.empty() ? std::string("own QoS") : diff) + ")";
    }
  }
  return out;
}

std::string liveliness(const Qos& q) {
  if (q.liveliness == Liveliness::kAutomatic && q.liveliness_lease_s == 0.0) return "-";
  return to_string(q.liveliness) + " " + seconds_or_dash(q.liveliness_lease_s);
}

}  // namespace

std::string markdown_table(const Contract& c) {
  std::ostringstream o;
  o << "| topic | type | reliability | durability | depth | deadline s | lifespan s | "
       "liveliness, lease s | publishers | subscribers |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& t : c.topics) {
    o << "| `" << t.name << "` | `" << t.type << "` | " << to_string(t.qos.reliability) << " | "
      << to_string(t.qos.durability) << " | " << t.qos.history_depth << " | "
      << seconds_or_dash(t.qos.deadline_s) << " | " << seconds_or_dash(t.qos.lifespan_s) << " | "
      << liveliness(t.qos) << " | " << endpoints(t.publishers, t.qos) << " | "
      << endpoints(t.subscribers, t.qos) << " |\n";
  }
  return o.str();
}

}  // namespace helmsman::contract
