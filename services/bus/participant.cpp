#include "services/bus/participant.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>
#include <fastrtps/types/TypesBase.h>
#include <fmt/core.h>
#include <spdlog/spdlog.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>

#include "services/bus/error.hpp"
#include "services/bus/topics.hpp"

namespace ffsim::bus {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

std::array<std::uint8_t, 16> guid_bytes(const rtps::GUID_t& g) {
  std::array<std::uint8_t, 16> out{};
  std::memcpy(out.data(), g.guidPrefix.value, 12);
  std::memcpy(out.data() + 12, g.entityId.value, 4);
  return out;
}

// The --qos files this process has loaded (Fast DDS keeps profiles process-wide; profile names must be
// unique).
void load_qos_file_once(const std::string& path) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard lock(mutex);
  if (loaded.contains(path)) return;
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) !=
      ReturnCode_t::RETCODE_OK) {
    throw InputError(fmt::format("--qos {}: not a readable Fast DDS XML profiles file", path));
  }
  loaded.insert(path);
}

void quiet_fastdds_log_once() {
  static std::once_flag once;
  // Fast DDS warnings (e.g. "Cannot get MAC addresses" in a private namespace) only at debug level.
  std::call_once(once, [] {
    dds::Log::SetVerbosity(spdlog::should_log(spdlog::level::debug) ? dds::Log::Kind::Warning
                                                                    : dds::Log::Kind::Error);
  });
}

}  // namespace

ParticipantKey key_of(const rtps::GuidPrefix_t& prefix) {
  ParticipantKey key{};
  std::memcpy(key.data(), prefix.value, key.size());
  return key;
}

class Participant::Listener : public dds::DomainParticipantListener {
 public:
  explicit Listener(Participant& owner) : owner_(owner) {}

  void on_participant_discovery(dds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    PeerInfo peer;
    peer.key = key_of(info.info.m_guid.guidPrefix);
    peer.name = info.info.m_participantName.to_string();
    const auto& data = info.info.m_userData.data_vec();
    peer.identity = parse_identity(std::string(data.begin(), data.end()));
    switch (info.status) {
      case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
        owner_.record_peer(PeerEvent::discovered, std::move(peer));
        break;
      case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
        owner_.record_peer(PeerEvent::removed, std::move(peer));
        break;
      case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
        owner_.record_peer(PeerEvent::dropped, std::move(peer));
        break;
      default:
        break;
    }
  }

  void on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    const bool alive = info.status == rtps::WriterDiscoveryInfo::DISCOVERED_WRITER ||
                       info.status == rtps::WriterDiscoveryInfo::CHANGED_QOS_WRITER;
    owner_.record_endpoint(guid_bytes(info.info.guid()), alive,
                           {info.info.topicName().to_string(), info.info.typeName().to_string(), true,
                            key_of(info.info.guid().guidPrefix)});
  }

  void on_subscriber_discovery(dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    const bool alive = info.status == rtps::ReaderDiscoveryInfo::DISCOVERED_READER ||
                       info.status == rtps::ReaderDiscoveryInfo::CHANGED_QOS_READER;
    owner_.record_endpoint(guid_bytes(info.info.guid()), alive,
                           {info.info.topicName().to_string(), info.info.typeName().to_string(), false,
                            key_of(info.info.guid().guidPrefix)});
  }

 private:
  Participant& owner_;
};

Participant::Participant(ParticipantOptions options) : options_(std::move(options)) {
  quiet_fastdds_log_once();
  if (options_.participant_id < 0 || options_.participant_id > 119) {
    throw InputError(
        fmt::format("participant id {} outside 0..119 (DESIGN §3 port arithmetic)", options_.participant_id));
  }
  if (options_.domain_id > 100) {
    throw InputError(
        fmt::format("domain id {} outside 0..100 (DESIGN §3 port arithmetic)", options_.domain_id));
  }
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos =
      participant_qos(options_.multi_host ? TransportProfile::multihost : TransportProfile::loopback);
  if (!options_.qos_file.empty()) {
    load_qos_file_once(options_.qos_file);
    dds::DomainParticipantQos from_file;
    if (factory->get_participant_qos_from_profile(kParticipantProfileName, from_file) ==
        ReturnCode_t::RETCODE_OK) {
      qos = from_file;
    }
  }
  if (!options_.multi_host) {
    // Fast DDS reads these at create_participant and turns any participant into a Discovery Server client
    // of the addresses they name, past the profile checked below.
    for (const char* name : {"ROS_DISCOVERY_SERVER", "FASTDDS_ENVIRONMENT_FILE"}) {
      if (const char* value = std::getenv(name); value != nullptr && *value != '\0') {
        throw InputError(fmt::format(
            "refusing to start participant {}: {}={} would make Fast DDS a discovery-server client off "
            "ffsim's loopback profile; unset it, or pass --multi-host",
            format_identity(options_.identity), name, value));
      }
    }
    if (auto why = loopback_violation(qos)) {
      throw InputError(
          fmt::format("refusing to start participant {} off loopback: {}; pass --multi-host to allow it",
                      format_identity(options_.identity), *why));
    }
  }
  const std::string identity = format_identity(options_.identity);
  qos.wire_protocol().participant_id = options_.participant_id;
  qos.name(identity);
  qos.user_data().data_vec(std::vector<rtps::octet>(identity.begin(), identity.end()));

  listener_ = std::make_unique<Listener>(*this);
  const auto mask = dds::StatusMask::none();
  participant_ = factory->create_participant(options_.domain_id, qos, listener_.get(), mask);
  if (participant_ == nullptr) {
    throw DdsError(
        fmt::format("cannot create participant {} (domain {}, participant id {}): is the id in use?",
                    identity, options_.domain_id, options_.participant_id));
  }
  spdlog::debug("participant up identity={} domain={} pid={}", identity, options_.domain_id,
                options_.participant_id);
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->set_listener(nullptr);
  // Endpoints were deleted by their wrappers; delete_contained_entities removes anything left, then the rest.
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

ParticipantKey Participant::key() const { return key_of(participant_->guid().guidPrefix); }

dds::Topic& Participant::topic(std::string_view name, dds::TypeSupport type) {
  if (auto it = topics_.find(name); it != topics_.end()) return *it->second;
  type->auto_fill_type_information(false);  // DESIGN §3: Cyclone matches on the type name
  type->auto_fill_type_object(false);
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(fmt::format("cannot register type {} for topic {}", type_name, name));
  }
  auto* t = participant_->create_topic(std::string(name), type_name, dds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw DdsError(fmt::format("cannot create topic {} ({})", name, type_name));
  topics_.emplace(std::string(name), t);
  return *t;
}

dds::Publisher& Participant::publisher(const std::string& partition) {
  if (auto it = publishers_.find(partition); it != publishers_.end()) return *it->second;
  dds::PublisherQos qos = dds::PUBLISHER_QOS_DEFAULT;
  if (!partition.empty()) qos.partition().push_back(partition.c_str());
  auto* p = participant_->create_publisher(qos);
  if (p == nullptr) throw DdsError(fmt::format("cannot create publisher (partition '{}')", partition));
  publishers_.emplace(partition, p);
  return *p;
}

dds::Subscriber& Participant::subscriber(const std::string& partition) {
  if (auto it = subscribers_.find(partition); it != subscribers_.end()) return *it->second;
  dds::SubscriberQos qos = dds::SUBSCRIBER_QOS_DEFAULT;
  for (const auto& name : split_partitions(partition)) qos.partition().push_back(name.c_str());
  auto* s = participant_->create_subscriber(qos);
  if (s == nullptr) throw DdsError(fmt::format("cannot create subscriber (partition '{}')", partition));
  subscribers_.emplace(partition, s);
  return *s;
}

dds::DataWriterQos Participant::writer_qos_for(QosRow row, dds::Publisher& publisher) const {
  dds::DataWriterQos qos = writer_qos(row);
  dds::DataWriterQos from_file;
  if (!options_.qos_file.empty() && publisher.get_datawriter_qos_from_profile(
                                        writer_profile_name(row), from_file) == ReturnCode_t::RETCODE_OK) {
    qos = from_file;
  }
  return qos;
}

dds::DataReaderQos Participant::reader_qos_for(QosRow row, dds::Subscriber& subscriber) const {
  dds::DataReaderQos qos = reader_qos(row);
  dds::DataReaderQos from_file;
  if (!options_.qos_file.empty() && subscriber.get_datareader_qos_from_profile(
                                        reader_profile_name(row), from_file) == ReturnCode_t::RETCODE_OK) {
    qos = from_file;
  }
  return qos;
}

void Participant::on_peer(PeerCallback callback) {
  std::lock_guard lock(callback_mutex_);  // waits for a callback in progress
  peer_callback_ = std::move(callback);
}

void Participant::record_peer(PeerEvent event, PeerInfo info) {
  {
    std::lock_guard lock(discovery_mutex_);
    if (event == PeerEvent::discovered) {
      // One identity, one participant (DESIGN §3): a second participant announcing an identity already held
      // (ours or a live peer's) is an impostor; it keeps no identity, so spoken_by() rejects all it writes.
      if (info.identity) {
        bool taken = info.identity == options_.identity;
        for (const auto& [key, p] : peers_)
          if (key != info.key && p.identity == info.identity) taken = true;
        if (taken) {
          spdlog::warn("participant '{}' announces {}, already held: its samples are treated as foreign",
                       info.name, format_identity(*info.identity));
          info.identity.reset();
        }
      }
      if (auto it = peers_.find(info.key); it != peers_.end() && !it->second.identity) info.identity.reset();
      peers_[info.key] = info;
    } else {
      peers_.erase(info.key);
      std::erase_if(endpoints_, [&](const auto& kv) { return kv.second.participant == info.key; });
    }
  }
  // Under callback_mutex_, so that on_peer({}) returns only once no callback runs: a node clears its callback
  // before the state the callback touches goes out of scope.
  std::lock_guard lock(callback_mutex_);
  if (peer_callback_) peer_callback_(event, info);
}

void Participant::record_endpoint(const std::array<std::uint8_t, 16>& guid, bool alive,
                                  EndpointRecord record) {
  std::lock_guard lock(discovery_mutex_);
  if (alive) {
    endpoints_[guid] = std::move(record);
  } else {
    endpoints_.erase(guid);
  }
}

std::optional<PeerInfo> Participant::peer(const ParticipantKey& key) const {
  std::lock_guard lock(discovery_mutex_);
  if (auto it = peers_.find(key); it != peers_.end()) return it->second;
  return std::nullopt;
}

std::vector<PeerInfo> Participant::peers() const {
  std::lock_guard lock(discovery_mutex_);
  std::vector<PeerInfo> out;
  for (const auto& [key, info] : peers_) out.push_back(info);
  return out;
}

std::vector<TopicSummary> Participant::discovered_topics() const {
  std::lock_guard lock(discovery_mutex_);
  const auto own = key();
  std::map<std::string, TopicSummary> by_name;
  for (const auto& [guid, e] : endpoints_) {
    if (e.participant == own) continue;
    auto& s = by_name[e.topic];
    s.name = e.topic;
    s.types.insert(e.type);
    (e.writer ? s.writers : s.readers) += 1;
  }
  std::vector<TopicSummary> out;
  for (auto& [name, s] : by_name) out.push_back(std::move(s));
  return out;
}

}  // namespace ffsim::bus
