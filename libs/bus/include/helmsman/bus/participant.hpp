#pragma once
// Thin typed layer over Fast DDS 2.9: one participant per process, typed writers and readers
// built from the topic contract by topic name. QoS comes from the contract only.

#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "helmsman/bus/bounds.hpp"
#include "helmsman/bus/event.hpp"
#include "helmsman/bus/serialized.hpp"
#include "helmsman/bus/types.hpp"
#include "helmsman/contract/contract.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class DataWriter;
class DataReader;
class TopicDataType;
}  // namespace eprosima::fastdds::dds

namespace helmsman::bus {

// DDS Security (Fast DDS's builtin PKI-DH authentication, Access-Permissions and AES-GCM-GMAC
// crypto) from a directory made by `./helmsman security init DIR`: DIR/identity_ca.cert.pem,
// DIR/permissions_ca.cert.pem, DIR/governance.p7s and per role DIR/roles/ROLE/cert.pem,
// key.pem, permissions.p7s. A participant takes its role's credentials (`identity`, or
// else its own service name), so sibling participants in other roles use theirs.
struct SecurityConfig {
  bool enabled = false;
  std::string dir;
  std::string identity;  // empty: the participant's service name
};

// Discovery and transport. Defaults: this host only (loopback UDP + shared memory).
// Across hosts: list the other hosts in `peers` and the local interface addresses in
// `interfaces`.
struct ParticipantConfig {
  int domain = 0;                       // DDS domain id [0, 232]
  std::vector<std::string> peers;       // unicast discovery peers (IPv4); empty: 127.0.0.1
  std::vector<std::string> interfaces;  // local IPv4 addresses to use; empty: 127.0.0.1 only
  bool shared_memory = true;            // same-host shared-memory transport
  int max_participants_per_host = 32;   // discovery probes this many participant ids per peer
  SecurityConfig security;
};

// The credential files of `role` under a security directory, in the order Fast DDS takes
// them. Throws std::runtime_error naming the first missing or unreadable file.
struct SecurityFiles {
  std::string identity_ca, identity_certificate, private_key;
  std::string permissions_ca, governance, permissions;
};
SecurityFiles security_files(const std::string& dir, const std::string& role);

// What the sample's writer put in the header plus what DDS knows.
struct SampleMeta {
  std::int64_t source_timestamp_ns = 0;  // writer's clock at write [ns]
  std::int64_t reception_timestamp_ns = 0;
};

class WriterCore;
class ReaderCore;

// Thrown by a typed reader's handler wrapper for a sample out of bounds; the reader reports
// it as kOversized and drops the sample.
struct OversizedSample : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <class T>
class Writer {
 public:
  explicit Writer(std::unique_ptr<WriterCore> core) : core_(std::move(core)) {}
  // False when DDS refused the sample, or it breaks the message bounds (bounds.hpp; not
  // written, event kOversized).
  bool write(const T& sample);
  int matched() const;
  // Waits up to timeout_s for reliable readers to acknowledge what was written.
  bool flush(double timeout_s);

 private:
  std::unique_ptr<WriterCore> core_;
};

template <class T>
using SampleHandler = std::function<void(const T&, const SampleMeta&)>;

template <class T>
class Reader {
 public:
  explicit Reader(std::unique_ptr<ReaderCore> core) : core_(std::move(core)) {}
  int matched() const;

 private:
  std::unique_ptr<ReaderCore> core_;
};

class Participant {
 public:
  // Throws std::runtime_error when DDS cannot create the participant; with security, its
  // message names the role, the directory and what Fast DDS's security plugins reported
  // (a missing file, a document whose signature does not verify, an expired grant...).
  Participant(const ParticipantConfig& config, const contract::Contract& contract,
              std::string service_name, EventHandler on_event);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // QoS: the contract's for `service` on that topic. Throws std::invalid_argument when the
  // topic is unknown, T is not the topic's type, or the service is not on that side.
  template <class T>
  Writer<T> writer(std::string_view topic) {
    return writer<T>(topic, "");
  }
  template <class T>
  Reader<T> reader(std::string_view topic, SampleHandler<T> handler) {
    return reader<T>(topic, "", std::move(handler));
  }
  // A contract topic whose name holds {vessel_id}: dds_name is its resolved name
  // (contract::resolve_name), which must match it.
  template <class T>
  Writer<T> writer(std::string_view topic, std::string_view dds_name) {
    return Writer<T>(make_writer(topic, dds_name, MessageTraits<T>::make_type()));
  }
  template <class T>
  Reader<T> reader(std::string_view topic, std::string_view dds_name, SampleHandler<T> handler) {
    // A sample out of bounds (bounds.hpp) is dropped before the handler sees it.
    auto raw = [h = std::move(handler)](const void* s, const SampleMeta& m) {
      const T& sample = *static_cast<const T*>(s);
      if (auto why = bound_violation(sample); !why.empty()) throw OversizedSample(why);
      h(sample, m);
    };
    return Reader<T>(make_reader(topic, dds_name, MessageTraits<T>::make_type(), std::move(raw)));
  }

  // The same endpoints carrying samples as serialized on the wire (recorder, replay), for
  // any contract topic whose type this build knows. A participant carries a type either
  // typed or serialized, not both (invalid_argument).
  Writer<SerializedSample> serialized_writer(std::string_view topic);
  Reader<SerializedSample> serialized_reader(std::string_view topic,
                                             SampleHandler<SerializedSample> handler);

  const std::string& service() const { return service_; }
  // How this participant was made: a sibling participant in another role uses it too.
  const ParticipantConfig& config() const { return config_; }
  const contract::Contract& contract() const { return contract_; }
  eprosima::fastdds::dds::DomainParticipant* native() const { return participant_; }

 private:
  std::unique_ptr<WriterCore> make_writer(std::string_view topic, std::string_view dds_name,
                                          eprosima::fastdds::dds::TopicDataType* type);
  std::unique_ptr<ReaderCore> make_reader(
      std::string_view topic, std::string_view dds_name,
      eprosima::fastdds::dds::TopicDataType* type,
      std::function<void(const void*, const SampleMeta&)> handler);

  ParticipantConfig config_;
  const contract::Contract& contract_;
  std::string service_;
  EventHandler on_event_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  struct Entities;
  std::unique_ptr<Entities> entities_;
};

// Non-template parts of the typed endpoints (keeps templates thin).
class WriterCore {
 public:
  virtual ~WriterCore() = default;
  virtual bool write(const void* sample) = 0;
  virtual int matched() const = 0;
  virtual bool flush(double timeout_s) = 0;
  // Reports a sample refused before DDS saw it (kOversized, `why`).
  virtual void refuse(const std::string& why) = 0;
};

class ReaderCore {
 public:
  virtual ~ReaderCore() = default;
  virtual int matched() const = 0;
};

template <class T>
bool Writer<T>::write(const T& sample) {
  if (auto why = bound_violation(sample); !why.empty()) {
    core_->refuse(why);
    return false;
  }
  return core_->write(&sample);
}
template <class T>
bool Writer<T>::flush(double timeout_s) {
  return core_->flush(timeout_s);
}
template <class T>
int Writer<T>::matched() const {
  return core_->matched();
}
template <class T>
int Reader<T>::matched() const {
  return core_->matched();
}

}  // namespace helmsman::bus
