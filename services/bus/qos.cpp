#include "services/bus/qos.hpp"

#include <cmath>
#include <memory>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fmt/core.h>

namespace ffsim::bus {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

eprosima::fastrtps::Duration_t duration(double seconds) {
  const double whole = std::floor(seconds);
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(whole),
                                        static_cast<std::uint32_t>(std::llround((seconds - whole) * 1e9)));
}

template <class Qos>
void apply_common(Qos& q, const QosSpec& s, std::int32_t depth, std::int32_t per_instance,
                  std::int32_t total) {
  q.reliability().kind = s.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind =
      s.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  q.history().kind = s.keep_all ? dds::KEEP_ALL_HISTORY_QOS : dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  q.resource_limits().max_instances = s.max_instances;
  q.resource_limits().max_samples_per_instance = per_instance;
  q.resource_limits().max_samples = total;
  q.resource_limits().allocated_samples = std::min(total, 64);
  // No data-sharing delivery (Fast DDS's default for unkeyed bounded types): its shared pool is not reused
  // until every data-sharing reader has taken a sample, so one reader that stops taking (a stalled tool, a
  // starved process) blocked the world's StepStatus writer after 257 steps and failed the run. User data go
  // through the SHM transport, where a slow reader only costs itself.
  q.data_sharing().off();
}

}  // namespace

dds::DataWriterQos writer_qos(QosRow row) {
  const auto& s = qos_spec(row);
  dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
  apply_common(q, s, s.writer_depth, std::max(s.writer_depth, s.max_samples_per_instance),
               s.max_instances * std::max(s.writer_depth, s.max_samples_per_instance));
  q.reliable_writer_qos().times.heartbeatPeriod = duration(s.heartbeat_period_s);
  return q;
}

dds::DataReaderQos reader_qos(QosRow row) {
  const auto& s = qos_spec(row);
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  apply_common(q, s, s.depth, s.max_samples_per_instance, s.max_samples);
  return q;
}

dds::DomainParticipantQos participant_qos(TransportProfile profile) {
  dds::DomainParticipantQos q = dds::PARTICIPANT_QOS_DEFAULT;
  auto& disc = q.wire_protocol().builtin.discovery_config;
  disc.leaseDuration = duration(kParticipantSpec.lease_duration_s);
  disc.leaseDuration_announcementperiod = duration(kParticipantSpec.announcement_period_s);
  if (profile == TransportProfile::multihost) {
    return q;  // builtin UDPv4 + SHM on every interface: only for network namespaces and containers
  }
  const std::string address(kParticipantSpec.loopback_address);
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = {address};
  udp->maxInitialPeersRange = static_cast<std::uint32_t>(kParticipantSpec.max_initial_peers_range);
  auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
  shm->healthy_check_timeout_ms(kParticipantSpec.shm_healthy_check_timeout_ms);
  q.transport().use_builtin_transports = false;
  q.transport().user_transports = {shm, udp};

  rtps::Locator_t peer;
  peer.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(peer, address);
  q.wire_protocol().builtin.initialPeersList.push_back(peer);

  rtps::Locator_t meta;  // port 0: Fast DDS picks the well-known port; a unicast locator disables multicast
  meta.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(meta, address);
  meta.port = 0;
  q.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(meta);
  // No default unicast locator list: Fast DDS then announces every transport's own (SHM, and UDPv4 on the
  // whitelisted 127.0.0.1), so user data between ffsim participants goes over shared memory. A UDP-only
  // list here sent every sample through the loopback socket (measured: the spacecraft's time mostly in
  // sendto/recvfrom/setsockopt at 16 spacecraft).
  return q;
}

std::optional<std::string> loopback_violation(const dds::DomainParticipantQos& q) {
  if (q.transport().use_builtin_transports) return "builtin transports listen on every interface";
  for (const auto& t : q.transport().user_transports) {
    if (std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t)) continue;
    auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t);
    if (!udp) return "a transport other than UDPv4 and SHM";
    if (udp->interfaceWhiteList.size() != 1 ||
        udp->interfaceWhiteList[0] != kParticipantSpec.loopback_address) {
      return "a UDPv4 transport not whitelisted to 127.0.0.1 alone";
    }
  }
  auto check = [](const rtps::LocatorList_t& list, const char* what) -> std::optional<std::string> {
    for (const auto& loc : list) {
      if (loc.kind == LOCATOR_KIND_SHM) continue;
      if (loc.kind != LOCATOR_KIND_UDPv4 ||
          rtps::IPLocator::toIPv4string(loc) != kParticipantSpec.loopback_address) {
        return fmt::format("{} locator {} is not on 127.0.0.1", what, rtps::IPLocator::to_string(loc));
      }
    }
    return std::nullopt;
  };
  const auto& b = q.wire_protocol().builtin;
  if (!b.metatrafficMulticastLocatorList.empty() ||
      !q.wire_protocol().default_multicast_locator_list.empty()) {
    return "a multicast locator";
  }
  if (b.metatrafficUnicastLocatorList.empty()) return "no metatraffic unicast locator (multicast discovery)";
  if (auto v = check(b.initialPeersList, "initial peer")) return v;
  if (auto v = check(b.metatrafficUnicastLocatorList, "metatraffic")) return v;
  if (auto v = check(q.wire_protocol().default_unicast_locator_list, "default unicast")) return v;
  return std::nullopt;
}

std::string writer_profile_name(QosRow row) { return fmt::format("ffsim.{}.writer", qos_spec(row).name); }
std::string reader_profile_name(QosRow row) { return fmt::format("ffsim.{}.reader", qos_spec(row).name); }

}  // namespace ffsim::bus
