#pragma once
// A service's view of samples as they cross the wire (recorder, live view): serialized
// readers on the given topics, on a participant of its own, since the node's participant
// carries the typed heartbeat and a participant carries a type either typed or serialized.
// DDS fault events go into the service's diagnostics as dds_<kind>.
#include <cstddef>
#include <functional>
#include <string_view>
#include <vector>

#include "helmsman/node/service.hpp"

namespace helmsman::node {

class WireTap {
 public:
  // index: the topic's position in `topics`. Called on DDS threads.
  using Handler =
      std::function<void(std::size_t index, const bus::SerializedSample&, const bus::SampleMeta&)>;
  WireTap(Context& context, std::string_view service,
          const std::vector<const contract::Topic*>& topics, Handler handler);

 private:
  bus::Participant participant_;
  std::vector<bus::Reader<bus::SerializedSample>> readers_;  // destroyed first
};

}  // namespace helmsman::node
