#pragma once
// DDS status events as plain data, surfaced to the service (never swallowed).

#include <cstdint>
#include <functional>
#include <string>

namespace helmsman::bus {

struct Event {
  enum class Kind {
    kMatched,            // a remote endpoint matched (count = current matches)
    kUnmatched,          // a remote endpoint went away
    kDeadlineMissed,     // offered (writer) or requested (reader) deadline missed
    kLivelinessLost,     // our writer failed to assert liveliness
    kLivelinessChanged,  // a remote writer became alive / not alive (count = alive writers)
    kIncompatibleQos,    // a remote endpoint does not match because of QoS (detail = policy)
    kSampleLost,         // samples known to be lost
    kSampleRejected,     // samples rejected by resource limits
    kHandlerError,       // a sample handler threw; the sample was dropped
    kOversized,          // a sample broke the message bounds (bounds.hpp): not written / dropped
  };
  Kind kind;
  std::string topic;
  bool writer_side = false;
  std::int32_t total_count = 0;    // cumulative count reported by DDS
  std::int32_t current_count = 0;  // matched / alive count where it applies
  std::string detail;
};

using EventHandler = std::function<void(const Event&)>;

const char* to_string(Event::Kind);
// Events a service should treat as a fault (logged at warn/error, counted in diagnostics).
bool is_fault(Event::Kind);

}  // namespace helmsman::bus
