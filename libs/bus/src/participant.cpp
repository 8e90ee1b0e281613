#include "helmsman/bus/participant.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <mutex>
#include <stdexcept>

#include "helmsman/support/enum_table.hpp"
#include "qos.hpp"
#include "security.hpp"

namespace helmsman::bus {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// RTPS well-known ports (spec 9.6.1.1): PB + DG*domain + d1 + PG*participant_id.
std::uint32_t metatraffic_unicast_port(int domain, int participant_id) {
  return static_cast<std::uint32_t>(7400 + 250 * domain + 10 + 2 * participant_id);
}

void add_transports(const ParticipantConfig& c, dds::DomainParticipantQos& pq) {
  pq.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList =
      c.interfaces.empty() ? std::vector<std::string>{"127.0.0.1"} : c.interfaces;
  pq.transport().user_transports.push_back(udp);
  if (c.shared_memory) {
    auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    shm->segment_size(16 * 1024 * 1024);  // room for several 2 MB camera frames
    pq.transport().user_transports.push_back(shm);
  }
}

// Unicast discovery: announce to every participant id on every peer, so discovery needs no
// multicast (loopback has none, and multi-host networks often drop it).
void add_peers(const ParticipantConfig& c, dds::DomainParticipantQos& pq) {
  const auto peers = c.peers.empty() ? std::vector<std::string>{"127.0.0.1"} : c.peers;
  for (const auto& peer : peers) {
    for (int id = 0; id < c.max_participants_per_host; ++id) {
      rtps::Locator_t loc;
      if (!eprosima::fastrtps::rtps::IPLocator::setIPv4(loc, peer)) {
        throw std::invalid_argument("discovery peer '" + peer + "' is not an IPv4 address");
      }
      loc.port = metatraffic_unicast_port(c.domain, id);
      pq.wire_protocol().builtin.initialPeersList.push_back(loc);
    }
  }
}

// Why create_participant failed, with what Fast DDS logged meanwhile.
// Fast DDS logs no reason when its security plugins refuse credentials, so they are checked
// again here to name the file at fault.
std::string creation_error(const ParticipantConfig& c, const std::string& role,
                           const std::string& errors) {
  const std::string logged = errors.empty() ? "no reason logged" : errors;
  if (!c.security.enabled) return "cannot create DDS participant: " + logged;
  const std::string problem = security_problem(security_files(c.security.dir, role));
  return "DDS Security refused the participant of role '" + role + "' with the credentials in " +
         c.security.dir + ": " + (problem.empty() ? logged : problem);
}

std::int64_t to_ns(const eprosima::fastrtps::rtps::Time_t& t) {
  return static_cast<std::int64_t>(t.seconds()) * 1'000'000'000LL + t.nanosec();
}

class WriterImpl final : public WriterCore, public dds::DataWriterListener {
 public:
  WriterImpl(dds::Publisher* pub, dds::Topic* topic, const dds::DataWriterQos& qos,
             EventHandler on_event)
      : pub_(pub), topic_name_(topic->get_name()), on_event_(std::move(on_event)) {
    writer_ = pub->create_datawriter(topic, qos, this, dds::StatusMask::all());
    if (writer_ == nullptr) {
      throw std::runtime_error("cannot create DDS writer on '" + topic_name_ + "'");
    }
  }
  ~WriterImpl() override {
    writer_->set_listener(nullptr);
    pub_->delete_datawriter(writer_);
  }
  bool write(const void* sample) override { return writer_->write(const_cast<void*>(sample)); }
  int matched() const override { return matched_; }
  bool flush(double timeout_s) override {
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               static_cast<long double>(timeout_s))) == ReturnCode_t::RETCODE_OK;
  }
  void refuse(const std::string& why) override {
    emit(Event::Kind::kOversized, ++oversized_, 0, why);
  }

  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& s) override {
    matched_ = s.current_count;
    emit(s.current_count_change >= 0 ? Event::Kind::kMatched : Event::Kind::kUnmatched,
         s.total_count, s.current_count, "");
  }
  void on_offered_deadline_missed(dds::DataWriter*,
                                  const dds::OfferedDeadlineMissedStatus& s) override {
    emit(Event::Kind::kDeadlineMissed, s.total_count, 0, "offered deadline");
  }
  void on_offered_incompatible_qos(dds::DataWriter*,
                                   const dds::OfferedIncompatibleQosStatus& s) override {
    emit(Event::Kind::kIncompatibleQos, static_cast<std::int32_t>(s.total_count), 0,
         policy_name(s.last_policy_id));
  }
  void on_liveliness_lost(dds::DataWriter*, const dds::LivelinessLostStatus& s) override {
    emit(Event::Kind::kLivelinessLost, s.total_count, 0, "");
  }

 private:
  void emit(Event::Kind k, std::int32_t total, std::int32_t current, std::string detail) {
    if (on_event_) on_event_(Event{k, topic_name_, true, total, current, std::move(detail)});
  }
  dds::Publisher* pub_;
  std::string topic_name_;
  EventHandler on_event_;
  dds::DataWriter* writer_ = nullptr;
  std::atomic<int> matched_{0};
  std::atomic<std::int32_t> oversized_{0};
};

class ReaderImpl final : public ReaderCore, public dds::DataReaderListener {
 public:
  using Handler = std::function<void(const void*, const SampleMeta&)>;
  ReaderImpl(dds::Subscriber* sub, dds::Topic* topic, const dds::DataReaderQos& qos,
             dds::TypeSupport type, Handler handler, EventHandler on_event)
      : sub_(sub),
        topic_name_(topic->get_name()),
        type_(std::move(type)),
        handler_(std::move(handler)),
        on_event_(std::move(on_event)),
        sample_(type_->createData()) {
    reader_ = sub->create_datareader(topic, qos, this, dds::StatusMask::all());
    if (reader_ == nullptr) {
      type_->deleteData(sample_);
      throw std::runtime_error("cannot create DDS reader on '" + topic_name_ + "'");
    }
  }
  ~ReaderImpl() override {
    reader_->set_listener(nullptr);
    sub_->delete_datareader(reader_);
    type_->deleteData(sample_);
  }
  int matched() const override { return matched_; }

  void on_data_available(dds::DataReader* r) override {
    std::lock_guard lock(take_mutex_);
    dds::SampleInfo info;
    while (r->take_next_sample(sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      deliver(SampleMeta{to_ns(info.source_timestamp), to_ns(info.reception_timestamp)});
    }
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) override {
    matched_ = s.current_count;
    emit(s.current_count_change >= 0 ? Event::Kind::kMatched : Event::Kind::kUnmatched,
         s.total_count, s.current_count, "");
  }
  void on_requested_deadline_missed(dds::DataReader*,
                                    const dds::RequestedDeadlineMissedStatus& s) override {
    emit(Event::Kind::kDeadlineMissed, s.total_count, 0, "requested deadline");
  }
  void on_liveliness_changed(dds::DataReader*, const dds::LivelinessChangedStatus& s) override {
    emit(Event::Kind::kLivelinessChanged, s.not_alive_count, s.alive_count,
         s.not_alive_count_change > 0 ? "writer not alive" : "writer alive");
  }
  void on_requested_incompatible_qos(dds::DataReader*,
                                     const dds::RequestedIncompatibleQosStatus& s) override {
    emit(Event::Kind::kIncompatibleQos, static_cast<std::int32_t>(s.total_count), 0,
         policy_name(s.last_policy_id));
  }
  void on_sample_lost(dds::DataReader*, const dds::SampleLostStatus& s) override {
    emit(Event::Kind::kSampleLost, s.total_count, 0, "");
  }
  void on_sample_rejected(dds::DataReader*, const dds::SampleRejectedStatus& s) override {
    emit(Event::Kind::kSampleRejected, static_cast<std::int32_t>(s.total_count), 0, "");
  }

 private:
  // No exception may escape into the DDS thread: report it and drop the sample.
  void deliver(const SampleMeta& meta) {
    try {
      handler_(sample_, meta);
    } catch (const OversizedSample& e) {
      emit(Event::Kind::kOversized, ++oversized_, 0, e.what());
    } catch (const std::exception& e) {
      emit(Event::Kind::kHandlerError, 0, 0, e.what());
    } catch (...) {
      emit(Event::Kind::kHandlerError, 0, 0, "unknown exception");
    }
  }
  void emit(Event::Kind k, std::int32_t total, std::int32_t current, std::string detail) {
    if (on_event_) on_event_(Event{k, topic_name_, false, total, current, std::move(detail)});
  }
  dds::Subscriber* sub_;
  std::string topic_name_;
  dds::TypeSupport type_;
  Handler handler_;
  EventHandler on_event_;
  void* sample_;
  dds::DataReader* reader_ = nullptr;
  std::mutex take_mutex_;
  std::atomic<int> matched_{0};
  std::int32_t oversized_ = 0;  // under take_mutex_
};

}  // namespace

struct Participant::Entities {
  dds::Publisher* publisher = nullptr;
  dds::Subscriber* subscriber = nullptr;
  std::map<std::string, dds::Topic*, std::less<>> topics;
  std::map<std::string, dds::TypeSupport, std::less<>> types;
};

Participant::Participant(const ParticipantConfig& config, const contract::Contract& contract,
                         std::string service_name, EventHandler on_event)
    : config_(config),
      contract_(contract),
      service_(std::move(service_name)),
      on_event_(std::move(on_event)),
      entities_(std::make_unique<Entities>()) {
  if (config.domain < 0 || config.domain > 232) {
    throw std::invalid_argument("DDS domain must be in [0, 232], got " +
                                std::to_string(config.domain));
  }
  dds::DomainParticipantQos pq = dds::PARTICIPANT_QOS_DEFAULT;
  pq.name("helmsman/" + service_);
  add_transports(config, pq);
  add_peers(config, pq);
  const std::string role = config.security.identity.empty() ? service_ : config.security.identity;
  if (config.security.enabled) add_security(config.security, role, pq);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  const std::string errors = errors_logged_during([&] {
    participant_ = factory->create_participant(static_cast<dds::DomainId_t>(config.domain), pq);
  });
  if (participant_ == nullptr) throw std::runtime_error(creation_error(config, role, errors));
  entities_->publisher = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  entities_->subscriber = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
}

Participant::~Participant() {
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

namespace {

// Registers the type once and creates the topic (named dds_name) once per participant.
dds::Topic* topic_for(dds::DomainParticipant* p,
                      std::map<std::string, dds::Topic*, std::less<>>& topics,
                      std::map<std::string, dds::TypeSupport, std::less<>>& types,
                      const contract::Topic& t, const std::string& dds_name,
                      dds::TypeSupport type) {
  if (type.get_type_name() != t.type) {
    throw std::invalid_argument("topic '" + t.name + "' carries " + t.type + ", not " +
                                type.get_type_name());
  }
  if (auto it = types.find(t.type);
      it != types.end() && is_serialized_type(it->second.get()) != is_serialized_type(type.get())) {
    throw std::invalid_argument("type " + t.type +
                                " is already registered the other way (typed / serialized)");
  }
  if (!types.contains(t.type)) {
    type.register_type(p);
    types.emplace(t.type, type);
  }
  if (auto it = topics.find(dds_name); it != topics.end()) return it->second;
  dds::Topic* topic = p->create_topic(dds_name, t.type, dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("cannot create DDS topic '" + dds_name + "'");
  topics.emplace(dds_name, topic);
  return topic;
}

// The DDS name of a contract topic: its own, or dds_name when that resolves it.
std::string dds_topic_name(const contract::Topic& t, std::string_view dds_name) {
  const bool pattern = t.name.find(contract::kVesselIdPlaceholder) != std::string::npos;
  if (dds_name.empty() && !pattern) return t.name;
  if (dds_name.empty()) {
    throw std::invalid_argument("topic '" + t.name + "' needs its {vessel_id} resolved");
  }
  if (!contract::name_matches(t.name, dds_name)) {
    throw std::invalid_argument("'" + std::string(dds_name) + "' is not a name of topic '" +
                                t.name + "'");
  }
  return std::string(dds_name);
}

const contract::Topic& contract_topic(const contract::Contract& c, std::string_view name) {
  if (const auto* t = c.find(name)) return *t;
  throw std::invalid_argument("topic '" + std::string(name) + "' is not in the contract");
}

// This service's QoS as the topic's writer or reader; not its role there: invalid_argument
// (a programming error in the service, reported as such).
const contract::Qos& role_qos(const contract::Contract& c, std::string_view topic,
                              const std::string& service, bool writer) {
  try {
    return writer ? c.writer_qos(topic, service) : c.reader_qos(topic, service);
  } catch (const std::out_of_range& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace

std::unique_ptr<WriterCore> Participant::make_writer(std::string_view topic,
                                                     std::string_view dds_name,
                                                     dds::TopicDataType* type) {
  dds::TypeSupport owned(type);  // owns the type from here, also when we throw
  const auto& t = contract_topic(contract_, topic);
  const contract::Qos& qos = role_qos(contract_, topic, service_, true);
  auto* dt = topic_for(participant_, entities_->topics, entities_->types, t,
                       dds_topic_name(t, dds_name), owned);
  return std::make_unique<WriterImpl>(entities_->publisher, dt, to_writer_qos(qos), on_event_);
}

std::unique_ptr<ReaderCore> Participant::make_reader(
    std::string_view topic, std::string_view dds_name, dds::TopicDataType* type,
    std::function<void(const void*, const SampleMeta&)> handler) {
  dds::TypeSupport owned(type);  // owns the type from here, also when we throw
  const auto& t = contract_topic(contract_, topic);
  const contract::Qos& qos = role_qos(contract_, topic, service_, false);
  auto* dt = topic_for(participant_, entities_->topics, entities_->types, t,
                       dds_topic_name(t, dds_name), owned);
  return std::make_unique<ReaderImpl>(entities_->subscriber, dt, to_reader_qos(qos),
                                      entities_->types.at(t.type), std::move(handler), on_event_);
}

namespace {

dds::TopicDataType* serialized_type_of(const contract::Contract& c, std::string_view topic) {
  const auto& t = contract_topic(c, topic);
  auto* type = make_serialized_type(t.type);
  if (type == nullptr) throw std::invalid_argument("no type support for " + t.type);
  return type;
}

}  // namespace

Writer<SerializedSample> Participant::serialized_writer(std::string_view topic) {
  return Writer<SerializedSample>(make_writer(topic, "", serialized_type_of(contract_, topic)));
}

Reader<SerializedSample> Participant::serialized_reader(std::string_view topic,
                                                        SampleHandler<SerializedSample> handler) {
  auto raw = [h = std::move(handler)](const void* s, const SampleMeta& m) {
    h(*static_cast<const SerializedSample*>(s), m);
  };
  return Reader<SerializedSample>(
      make_reader(topic, "", serialized_type_of(contract_, topic), std::move(raw)));
}

const char* to_string(Event::Kind k) {
  constexpr std::array kNames{
      "matched",          "unmatched",   "deadline_missed", "liveliness_lost", "liveliness_changed",
      "incompatible_qos", "sample_lost", "sample_rejected", "handler_error",   "oversized"};
  static_assert(support::covers<Event::Kind::kOversized>(kNames));
  return support::lookup(kNames, k, "unknown");
}

bool is_fault(Event::Kind k) {
  return k != Event::Kind::kMatched && k != Event::Kind::kUnmatched &&
         k != Event::Kind::kLivelinessChanged;
}

}  // namespace helmsman::bus
