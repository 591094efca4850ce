// services/bus over real DDS (in a private namespace): identities on the wire, partitions, the Ready
// handshake (DESIGN §4), --qos layering and the refusal to leave loopback (DESIGN §3).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "services/bus/endpoint.hpp"
#include "services/bus/ready.hpp"

using namespace std::chrono_literals;
using namespace ffsim::bus;

namespace {
ParticipantOptions options(int pid, PeerIdentity who, std::uint32_t domain = 5) {
  ParticipantOptions o;
  o.domain_id = domain;
  o.participant_id = pid;
  o.identity = std::move(who);
  return o;
}

template <class Pred>
bool eventually(Pred pred, std::chrono::milliseconds timeout = 10s) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (pred()) return true;
    std::this_thread::sleep_for(10ms);
  }
  return pred();
}
}  // namespace

TEST(BusParticipant, ReadersLearnWhoWroteASample) {
  Participant world(options(0, {ParticipantKind::world, 0}));
  Participant sc3(options(2, {ParticipantKind::spacecraft, 3}));
  std::mutex m;
  std::vector<SampleOrigin> origins;
  Reader<ffsim::Actuation> reader(world, topic::actuation,
                                  [&](const ffsim::Actuation&, const SampleOrigin& o) {
                                    std::lock_guard lock(m);
                                    origins.push_back(o);
                                  });
  Writer<ffsim::Actuation> writer(sc3, topic::actuation);
  ASSERT_EQ(writer.wait_for_matched(1, 10s), 1);
  ASSERT_TRUE(eventually([&] { return world.peer(sc3.key()).has_value(); }));
  std::this_thread::sleep_for(300ms);
  ffsim::Actuation a;
  a.sc_id(3);
  writer.write(a);
  ASSERT_TRUE(eventually([&] {
    std::lock_guard lock(m);
    return !origins.empty();
  }));
  std::lock_guard lock(m);
  ASSERT_TRUE(origins[0].identity.has_value());
  EXPECT_EQ(*origins[0].identity, (PeerIdentity{ParticipantKind::spacecraft, 3}));
  EXPECT_EQ(origins[0].participant, sc3.key());
}

TEST(BusParticipant, PerSpacecraftPartitionsSeparateSpacecraft) {
  Participant world(options(0, {ParticipantKind::world, 0}));
  Participant sc1(options(2, {ParticipantKind::spacecraft, 1}));
  Participant sc2(options(3, {ParticipantKind::spacecraft, 2}));
  Writer<ffsim::SensorFrame> to1(world, topic::sensors, EndpointOptions::for_spacecraft(1));
  std::atomic<int> got1{0}, got2{0};
  Reader<ffsim::SensorFrame> r1(
      sc1, topic::sensors, [&](const auto&, const auto&) { ++got1; }, EndpointOptions::for_spacecraft(1));
  Reader<ffsim::SensorFrame> r2(
      sc2, topic::sensors, [&](const auto&, const auto&) { ++got2; }, EndpointOptions::for_spacecraft(2));
  ASSERT_EQ(to1.wait_for_matched(1, 10s), 1);
  ASSERT_TRUE(eventually([&] { return r1.matched() == 1; }));
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(r2.matched(), 0) << "sc/2 must not match the world's sc/1 writer";
  to1.write(ffsim::SensorFrame{});
  ASSERT_TRUE(eventually([&] { return got1.load() == 1; }));
  EXPECT_EQ(got2.load(), 0);
  EXPECT_THROW(Writer<ffsim::SensorFrame>(world, topic::sensors), DdsError)
      << "per-spacecraft topic, no partition";
  EXPECT_THROW(Writer<ffsim::NavState>(world, topic::sensors), DdsError) << "wrong type for the topic";
}

TEST(BusParticipant, ReadyHandshakeWaitsForMatchesAndNamesTheMissing) {
  Participant world(options(0, {ParticipantKind::world, 0}));
  ReadyTracker tracker(world);
  Writer<ffsim::SensorFrame> frames(world, topic::sensors, EndpointOptions::for_spacecraft(4));

  Participant sc4(options(2, {ParticipantKind::spacecraft, 4}));
  Reader<ffsim::SensorFrame> sensors(
      sc4, topic::sensors, [](const auto&, const auto&) {}, EndpointOptions::for_spacecraft(4));
  Writer<ffsim::Ready> ready(sc4, topic::ready);
  ffsim::Ready r;
  r.kind(to_wire(ParticipantKind::spacecraft));
  r.id(4);
  r.pid(static_cast<std::uint32_t>(::getpid()));
  announce_ready(ready, r, all_matched(sensors), 10s);

  const MemberKey expected[] = {{ParticipantKind::spacecraft, 4}, {ParticipantKind::ground, 0}};
  const auto missing = tracker.wait_for(expected, 3s);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(describe_member(missing[0]), "ground");
  ASSERT_TRUE(tracker.ready_of({ParticipantKind::spacecraft, 4}).has_value());
  EXPECT_EQ(tracker.ready_of({ParticipantKind::spacecraft, 4})->pid(),
            static_cast<std::uint32_t>(::getpid()));

  // A member whose endpoints never match does not announce, and says which endpoint is unmatched.
  Participant lonely(options(3, {ParticipantKind::spacecraft, 9}));
  Reader<ffsim::SensorFrame> nobody(
      lonely, topic::sensors, [](const auto&, const auto&) {}, EndpointOptions::for_spacecraft(9));
  Writer<ffsim::Ready> ready9(lonely, topic::ready);
  try {
    announce_ready(ready9, r, all_matched(nobody), 500ms);
    FAIL() << "expected a Timeout";
  } catch (const Timeout& e) {
    EXPECT_NE(std::string(e.what()).find("ffsim/sim/sensors"), std::string::npos) << e.what();
  }
}

TEST(BusParticipant, QosFileReplacesARowAndMayNotLeaveLoopback) {
  const std::string path = "/tmp/ffsim_bus_test_qos_" + std::to_string(::getpid()) + ".xml";
  {
    std::ofstream f(path);
    f << R"(<?xml version="1.0" encoding="UTF-8" ?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <data_writer profile_name="ffsim.state.writer">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>7</depth></historyQos></topic>
    <qos><durability><kind>TRANSIENT_LOCAL</kind></durability><reliability><kind>RELIABLE</kind></reliability></qos>
  </data_writer>
  <participant profile_name="ffsim.participant"><rtps><useBuiltinTransports>true</useBuiltinTransports></rtps></participant>
</profiles></dds>)";
  }
  auto o = options(0, {ParticipantKind::tool, 1});
  o.qos_file = path;
  EXPECT_THROW(Participant{o}, ffsim::InputError) << "the file's participant profile uses builtin transports";
  o.multi_host = true;  // allowed with --multi-host; never enabled here beyond construction in this namespace
  {
    Participant p(o);
    auto& pub = p.publisher("");
    EXPECT_EQ(p.writer_qos_for(QosRow::state, pub).history().depth, 7)
        << "the file's row replaces the table's";
    EXPECT_EQ(p.writer_qos_for(QosRow::lockstep, pub).history().depth,
              qos_spec(QosRow::lockstep).writer_depth)
        << "rows the file omits keep the table";
  }
  std::remove(path.c_str());
  auto bad = options(0, {ParticipantKind::tool, 2});
  bad.qos_file = "/nonexistent/ffsim.xml";
  EXPECT_THROW(Participant{bad}, ffsim::InputError);
  EXPECT_THROW(Participant(options(120, {ParticipantKind::tool, 3})), ffsim::InputError)
      << "participant id past 119";
  EXPECT_THROW(Participant(options(1, {ParticipantKind::tool, 3}, 101)), ffsim::InputError)
      << "domain past 100";
}

// Fast DDS turns a participant into a Discovery Server client of whatever these variables name, whatever its
// QoS says: off loopback, they are refused (the address below is TEST-NET-2 and nothing is sent to it).
TEST(BusParticipant, DiscoveryServerEnvironmentMayNotLeaveLoopback) {
  for (const char* name : {"ROS_DISCOVERY_SERVER", "FASTDDS_ENVIRONMENT_FILE"}) {
    ::setenv(name, name == std::string("ROS_DISCOVERY_SERVER") ? "198.51.100.1:11811" : "/tmp/none.json", 1);
    try {
      Participant p(options(4, {ParticipantKind::tool, 4}));
      ADD_FAILURE() << name << " set: the participant started";
    } catch (const ffsim::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
    ::unsetenv(name);
  }
  Participant p(options(4, {ParticipantKind::tool, 4}));  // and without them it starts
}
