#pragma once
// The one QoS table of ffsim (DESIGN §3). Plain data, no DDS header: services/bus/qos.cpp turns a row into
// Fast DDS QoS, and ffsim-qosgen turns the same rows into the Fast DDS XML profile (ffsim_profiles.xml) and
// the C header the Cyclone DDS probes use (ffsim_qos_c.h). Change a QoS here and every vendor side follows.
#include <array>
#include <cstdint>
#include <string_view>

namespace ffsim::bus {

enum class QosRow : std::uint8_t {
  lockstep,        // ready-to-run data of one step: reliable, volatile, keep-last 4, fast heartbeats
  state,           // latest state for late joiners: reliable, transient-local, keep-last 1
  command,         // commands and replies: reliable, volatile (never replayed to late joiners), keep-last 16
  archive_reader,  // the ground's archive readers: reliable, volatile, keep-all (bounded)
};

struct QosSpec {
  QosRow row;
  std::string_view name;  // profile names: ffsim.<name>.writer / ffsim.<name>.reader
  bool reliable;
  bool transient_local;
  bool keep_all;
  std::int32_t depth;          // readers' keep-last depth (ignored with keep_all)
  std::int32_t writer_depth;   // writers' keep-last depth: what a lagging reliable reader still gets
  std::int32_t max_instances;  // DESIGN §3: >= 256 everywhere (Fast DDS's default is 10)
  std::int32_t max_samples_per_instance;  // readers
  std::int32_t max_samples;               // readers
  double heartbeat_period_s;              // reliable writers
};

inline constexpr std::int32_t kMaxInstances = 256;

// A reliable KEEP_LAST writer drops its oldest sample of an instance once `writer_depth` newer ones exist,
// acked or not. Lockstep readers keep up by construction (they wait on step stamps), but the ground's archive
// readers are barrier members only every decision period: a CPU-starved ground must not lose rows, so every
// writer keeps 256 samples per instance (about a second of a 4-spacecraft run at full speed) while readers
// keep their depth.
inline constexpr std::int32_t kWriterDepth = 256;

inline constexpr std::array<QosSpec, 4> kQosTable{{
    {QosRow::lockstep, "lockstep", true, false, false, 4, kWriterDepth, kMaxInstances, 4, kMaxInstances * 4,
     0.05},
    {QosRow::state, "state", true, true, false, 1, kWriterDepth, kMaxInstances, 1, kMaxInstances, 0.1},
    {QosRow::command, "command", true, false, false, 16, kWriterDepth, kMaxInstances, 16, kMaxInstances * 16,
     0.05},
    {QosRow::archive_reader, "archive_reader", true, false, true, 1, 1, kMaxInstances, 4096,
     kMaxInstances * 4096, 0.05},
}};

constexpr const QosSpec& qos_spec(QosRow row) { return kQosTable[static_cast<std::size_t>(row)]; }

// Participant-level settings (DESIGN §3).
struct ParticipantSpec {
  double lease_duration_s;
  double announcement_period_s;
  std::int32_t max_initial_peers_range;  // initial peers 127.0.0.1 expanded to participant ids 0..range-1
  std::string_view loopback_address;
  // How long an SHM listener may not answer before its writers declare its port dead; from then on it hears
  // nothing over SHM. Fast DDS's default, 1 s, made a deputy SIGSTOPped for 1.6 s deaf to the world's
  // `dropped` frames (it exited 1, not 3) or stalled a peer's write past a 1 s member timeout in ~10 % of
  // runs (tests/integration/run_test.cpp, StalledDeputy…); with 5 s, 0 of 45.
  std::uint32_t shm_healthy_check_timeout_ms;
};
inline constexpr ParticipantSpec kParticipantSpec{2.0, 0.5, 64, "127.0.0.1", 5000};

}  // namespace ffsim::bus
