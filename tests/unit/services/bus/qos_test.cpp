// services/bus/qos_table, topics and qos: one QoS table (DESIGN §3) from which the Fast DDS QoS, the
// generated XML profile and the Cyclone header all come; the loopback profile and its check.
#include <set>
#include <string>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <gtest/gtest.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include "services/bus/qos.hpp"
#include "services/bus/reflect/dispatch.hpp"
#include "services/bus/topics.hpp"

namespace fdds = eprosima::fastdds::dds;
using namespace ffsim::bus;

TEST(Topics, EveryRowNamesAContractTypeOnce) {
  std::set<std::string_view> names;
  for (const auto& row : kTopics) {
    EXPECT_TRUE(names.insert(row.name).second) << "duplicate topic " << row.name;
    EXPECT_TRUE(row.name.starts_with("ffsim/")) << row.name;
    EXPECT_TRUE(ffsim::reflect::with_type(row.type, []<class T>() {})) << row.type << " is not in idl/";
    EXPECT_TRUE(find_topic(row.name).has_value());
  }
  EXPECT_FALSE(find_topic("ffsim/nope").has_value());
  EXPECT_EQ(spacecraft_partition(12), "sc/12");
  EXPECT_EQ(spacecraft_partitions({2, 13}), "sc/2,sc/13");
  EXPECT_EQ(split_partitions("sc/2,sc/13"), (std::vector<std::string>{"sc/2", "sc/13"}));
  EXPECT_EQ(split_partitions("sc/*"), (std::vector<std::string>{"sc/*"}));
  EXPECT_TRUE(split_partitions("").empty());  // the default partition
  EXPECT_TRUE(split_partitions(",").empty());
}

TEST(QosTable, RowsFollowDesign) {
  // DESIGN §3: lockstep reliable, volatile, keep-last 4, heartbeat 50 ms; state transient-local keep-last 1;
  // max_instances >= 256 everywhere.
  const auto& lock = qos_spec(QosRow::lockstep);
  EXPECT_TRUE(lock.reliable);
  EXPECT_FALSE(lock.transient_local);
  EXPECT_EQ(lock.depth, 4);
  EXPECT_DOUBLE_EQ(lock.heartbeat_period_s, 0.05);
  const auto& state = qos_spec(QosRow::state);
  EXPECT_TRUE(state.transient_local);
  EXPECT_EQ(state.depth, 1);
  EXPECT_TRUE(qos_spec(QosRow::archive_reader).keep_all);
  for (std::size_t i = 0; i < kQosTable.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(kQosTable[i].row), i) << "rows must be in enum order";
    EXPECT_GE(kQosTable[i].max_instances, 256);
    EXPECT_GE(kQosTable[i].max_samples, kQosTable[i].max_instances * kQosTable[i].max_samples_per_instance);
  }
}

TEST(Qos, WriterAndReaderQosComeFromTheTable) {
  for (const auto& s : kQosTable) {
    const auto w = writer_qos(s.row);
    const auto r = reader_qos(s.row);
    EXPECT_EQ(w.reliability().kind == fdds::RELIABLE_RELIABILITY_QOS, s.reliable);
    EXPECT_EQ(r.durability().kind == fdds::TRANSIENT_LOCAL_DURABILITY_QOS, s.transient_local);
    EXPECT_EQ(r.history().kind == fdds::KEEP_ALL_HISTORY_QOS, s.keep_all);
    EXPECT_EQ(w.history().depth, s.writer_depth);
    EXPECT_EQ(r.history().depth, s.depth);
    EXPECT_GE(w.resource_limits().max_samples_per_instance, w.history().depth);
    EXPECT_EQ(r.resource_limits().max_instances, s.max_instances);
    EXPECT_EQ(r.resource_limits().max_samples, s.max_samples);
    EXPECT_NEAR(w.reliable_writer_qos().times.heartbeatPeriod.to_ns() * 1e-9, s.heartbeat_period_s, 1e-9);
  }
}

TEST(Qos, LoopbackProfileStaysOnLoopback) {
  const auto q = participant_qos(TransportProfile::loopback);
  EXPECT_FALSE(loopback_violation(q).has_value()) << loopback_violation(q).value_or("");
  EXPECT_FALSE(q.transport().use_builtin_transports);
  EXPECT_DOUBLE_EQ(q.wire_protocol().builtin.discovery_config.leaseDuration.to_ns() * 1e-9, 2.0);
  EXPECT_DOUBLE_EQ(q.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod.to_ns() * 1e-9,
                   0.5);
  bool udp_seen = false, shm_seen = false;
  for (const auto& t : q.transport().user_transports) {
    if (auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t)) {
      udp_seen = true;
      EXPECT_GE(udp->maxInitialPeersRange, 64u);
    }
    if (auto shm = std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t)) {
      shm_seen = true;
      EXPECT_EQ(shm->healthy_check_timeout_ms(), 5000u);
    }
  }
  EXPECT_TRUE(udp_seen);
  EXPECT_TRUE(shm_seen);
}

TEST(Qos, LoopbackCheckCatchesEveryWayOut) {
  EXPECT_TRUE(loopback_violation(participant_qos(TransportProfile::multihost)).has_value());
  auto q = participant_qos(TransportProfile::loopback);
  q.transport().use_builtin_transports = true;
  EXPECT_TRUE(loopback_violation(q).has_value());

  q = participant_qos(TransportProfile::loopback);
  for (auto& t : q.transport().user_transports) {
    if (auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t)) {
      udp->interfaceWhiteList = {"192.0.2.2"};
    }
  }
  EXPECT_TRUE(loopback_violation(q).has_value());

  q = participant_qos(TransportProfile::loopback);
  eprosima::fastrtps::rtps::Locator_t peer;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, "192.0.2.9");
  q.wire_protocol().builtin.initialPeersList.push_back(peer);
  EXPECT_TRUE(loopback_violation(q).has_value());

  q = participant_qos(TransportProfile::loopback);
  q.wire_protocol().builtin.metatrafficUnicastLocatorList.clear();  // would fall back to multicast discovery
  EXPECT_TRUE(loopback_violation(q).has_value());
}

// The XML profile ffsim-qosgen wrote at build time holds the same QoS as the table (one source, DESIGN §3).
TEST(QosXml, GeneratedProfileEqualsTheTable) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  ASSERT_EQ(factory->load_XML_profiles_file(FFSIM_QOS_XML), ReturnCode_t::RETCODE_OK) << FFSIM_QOS_XML;
  fdds::DomainParticipantQos pq;
  ASSERT_EQ(factory->get_participant_qos_from_profile(kParticipantProfileName, pq), ReturnCode_t::RETCODE_OK);
  EXPECT_FALSE(loopback_violation(pq).has_value()) << loopback_violation(pq).value_or("");
  const auto expected = participant_qos(TransportProfile::loopback);
  EXPECT_EQ(pq.wire_protocol().builtin.discovery_config.leaseDuration,
            expected.wire_protocol().builtin.discovery_config.leaseDuration);
  EXPECT_EQ(pq.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod,
            expected.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod);
  int shm_checked = 0;
  for (const auto& t : pq.transport().user_transports) {
    if (auto shm = std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t)) {
      EXPECT_EQ(shm->healthy_check_timeout_ms(), kParticipantSpec.shm_healthy_check_timeout_ms);
      ++shm_checked;
    }
  }
  EXPECT_EQ(shm_checked, 1) << "the profile's SHM transport";

  // A disabled participant sends nothing; it only lets us resolve the endpoint profiles.
  fdds::DomainParticipantFactoryQos fq;
  factory->get_qos(fq);
  fq.entity_factory().autoenable_created_entities = false;
  factory->set_qos(fq);
  auto* participant = factory->create_participant(0, participant_qos(TransportProfile::loopback));
  ASSERT_NE(participant, nullptr);
  auto* pub = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  auto* sub = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  for (const auto& s : kQosTable) {
    fdds::DataWriterQos w;
    fdds::DataReaderQos r;
    ASSERT_EQ(pub->get_datawriter_qos_from_profile(writer_profile_name(s.row), w), ReturnCode_t::RETCODE_OK);
    ASSERT_EQ(sub->get_datareader_qos_from_profile(reader_profile_name(s.row), r), ReturnCode_t::RETCODE_OK);
    const auto wt = writer_qos(s.row);
    const auto rt = reader_qos(s.row);
    EXPECT_EQ(w.reliability().kind, wt.reliability().kind) << s.name;
    EXPECT_EQ(w.durability().kind, wt.durability().kind) << s.name;
    EXPECT_EQ(w.history().kind, wt.history().kind) << s.name;
    EXPECT_EQ(w.history().depth, wt.history().depth) << s.name;
    EXPECT_EQ(w.resource_limits().max_samples, wt.resource_limits().max_samples) << s.name;
    EXPECT_EQ(w.resource_limits().max_instances, wt.resource_limits().max_instances) << s.name;
    EXPECT_EQ(w.resource_limits().max_samples_per_instance, wt.resource_limits().max_samples_per_instance);
    EXPECT_EQ(w.reliable_writer_qos().times.heartbeatPeriod, wt.reliable_writer_qos().times.heartbeatPeriod);
    EXPECT_EQ(r.reliability().kind, rt.reliability().kind) << s.name;
    EXPECT_EQ(r.durability().kind, rt.durability().kind) << s.name;
    EXPECT_EQ(r.history().kind, rt.history().kind) << s.name;
    EXPECT_EQ(r.history().depth, rt.history().depth) << s.name;
    EXPECT_EQ(r.resource_limits().max_instances, rt.resource_limits().max_instances) << s.name;
    EXPECT_EQ(w.data_sharing().kind(), fdds::OFF) << s.name;
    EXPECT_EQ(r.data_sharing().kind(), fdds::OFF) << s.name;
    EXPECT_EQ(wt.data_sharing().kind(), fdds::OFF) << s.name;
    EXPECT_EQ(rt.data_sharing().kind(), fdds::OFF) << s.name;
  }
  participant->delete_contained_entities();
  factory->delete_participant(participant);
}
