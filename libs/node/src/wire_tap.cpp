#include "helmsman/node/wire_tap.hpp"

#include <string>

namespace helmsman::node {

WireTap::WireTap(Context& ctx, std::string_view service,
                 const std::vector<const contract::Topic*>& topics, Handler handler)
    : participant_(ctx.bus_config, ctx.bus.contract(), std::string(service),
                   [&ctx](const bus::Event& e) {
                     if (bus::is_fault(e.kind)) {
                       ctx.diagnostics.report(std::string("dds_") + bus::to_string(e.kind),
                                              Level::kWarn, e.topic + ": " + e.detail);
                     }
                   }) {
  for (std::size_t i = 0; i < topics.size(); ++i) {
    readers_.push_back(participant_.serialized_reader(
        topics[i]->name, [handler, i](const bus::SerializedSample& s, const bus::SampleMeta& m) {
          handler(i, s, m);
        }));
  }
}

}  // namespace helmsman::node
