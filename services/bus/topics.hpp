#pragma once
// ffsim's topology: every topic, its type, key, QoS rows, partition rule, writers and readers (DESIGN §3).
// The one place a topic name is spelled; nodes use the constants in ffsim::bus::topic.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "services/bus/qos_table.hpp"

namespace ffsim::bus {

enum class PartitionRule : std::uint8_t {
  none,           // default partition
  per_spacecraft  // partition sc/<id>: only the addressed spacecraft matches
};

struct TopicRow {
  std::string_view name;
  std::string_view type;  // registered type name, ffsim::<Type>
  std::string_view key;   // key field(s), for documentation and `ffsim topic list`
  QosRow writer_qos;
  QosRow reader_qos;  // ordinary readers; the ground's archive readers use QosRow::archive_reader
  PartitionRule partition;
  std::string_view writers;
  std::string_view readers;
};

namespace topic {
inline constexpr std::string_view ready = "ffsim/sim/ready";
inline constexpr std::string_view sensors = "ffsim/sim/sensors";
inline constexpr std::string_view actuation = "ffsim/sim/actuation";
inline constexpr std::string_view step_status = "ffsim/sim/step_status";
inline constexpr std::string_view ground_step = "ffsim/sim/ground_step";
inline constexpr std::string_view truth = "ffsim/sim/truth";
inline constexpr std::string_view nav = "ffsim/formation/nav";
inline constexpr std::string_view housekeeping = "ffsim/tm/housekeeping";
inline constexpr std::string_view maneuver = "ffsim/tm/maneuver";
inline constexpr std::string_view ack = "ffsim/tm/ack";
inline constexpr std::string_view playback_housekeeping = "ffsim/tm/playback/housekeeping";
inline constexpr std::string_view playback_nav = "ffsim/tm/playback/nav";
inline constexpr std::string_view playback_maneuver = "ffsim/tm/playback/maneuver";
inline constexpr std::string_view playback_truth = "ffsim/tm/playback/truth";
inline constexpr std::string_view playback_step_status = "ffsim/tm/playback/step_status";
inline constexpr std::string_view watermark = "ffsim/ground/watermark";
inline constexpr std::string_view chief = "ffsim/ground/chief";
inline constexpr std::string_view guidance = "ffsim/ground/guidance";
inline constexpr std::string_view command = "ffsim/ground/command";
inline constexpr std::string_view console_request = "ffsim/console/request";
inline constexpr std::string_view console_reply = "ffsim/console/reply";
}  // namespace topic

// Ready is transient-local (not lockstep as DESIGN once said) so a member's Ready is not lost when the
// world's reader matches after it was written.
inline constexpr std::array<TopicRow, 21> kTopics{{
    {topic::ready, "ffsim::Ready", "kind, id", QosRow::state, QosRow::state, PartitionRule::none,
     "every member", "world"},
    {topic::sensors, "ffsim::SensorFrame", "sc_id", QosRow::lockstep, QosRow::lockstep,
     PartitionRule::per_spacecraft, "world", "spacecraft <id>"},
    {topic::actuation, "ffsim::Actuation", "sc_id", QosRow::lockstep, QosRow::lockstep, PartitionRule::none,
     "spacecraft", "world"},
    {topic::step_status, "ffsim::StepStatus", "", QosRow::lockstep, QosRow::lockstep, PartitionRule::none,
     "world", "all"},
    {topic::ground_step, "ffsim::GroundStep", "", QosRow::lockstep, QosRow::lockstep, PartitionRule::none,
     "ground", "world"},
    {topic::truth, "ffsim::TruthFrame", "", QosRow::lockstep, QosRow::lockstep, PartitionRule::none, "world",
     "ground (never flight software)"},
    {topic::nav, "ffsim::NavState", "sc_id", QosRow::lockstep, QosRow::lockstep,
     PartitionRule::per_spacecraft,
     "spacecraft (in its partition sc/<id>; the chief in sc/chief when chief-only)",
     "peers (their partitions, or sc/chief: DESIGN §4), ground (sc/*)"},
    {topic::housekeeping, "ffsim::Housekeeping", "sc_id", QosRow::state, QosRow::state, PartitionRule::none,
     "spacecraft", "ground, console"},
    {topic::maneuver, "ffsim::ManeuverReport", "sc_id", QosRow::state, QosRow::state, PartitionRule::none,
     "spacecraft", "ground"},
    {topic::ack, "ffsim::CommandAck", "sc_id", QosRow::command, QosRow::command,
     PartitionRule::per_spacecraft, "spacecraft", "ground"},
    {topic::playback_housekeeping, "ffsim::Housekeeping", "sc_id", QosRow::command, QosRow::archive_reader,
     PartitionRule::none, "spacecraft", "ground (after a restart)"},
    {topic::playback_nav, "ffsim::NavState", "sc_id", QosRow::command, QosRow::archive_reader,
     PartitionRule::none, "spacecraft", "ground (after a restart)"},
    {topic::playback_maneuver, "ffsim::ManeuverReport", "sc_id", QosRow::command, QosRow::archive_reader,
     PartitionRule::none, "spacecraft", "ground (after a restart)"},
    {topic::playback_truth, "ffsim::TruthFrame", "", QosRow::command, QosRow::archive_reader,
     PartitionRule::none, "world", "ground (after a restart)"},
    {topic::playback_step_status, "ffsim::StepStatus", "", QosRow::command, QosRow::archive_reader,
     PartitionRule::none, "world", "ground (after a restart)"},
    {topic::watermark, "ffsim::ArchiveWatermark", "sc_id", QosRow::state, QosRow::state, PartitionRule::none,
     "ground", "spacecraft, world"},
    {topic::chief, "ffsim::ChiefAssignment", "formation_id", QosRow::state, QosRow::state,
     PartitionRule::none, "ground", "all"},
    {topic::guidance, "ffsim::FormationGuidance", "sc_id", QosRow::state, QosRow::state, PartitionRule::none,
     "ground", "spacecraft"},
    {topic::command, "ffsim::Command", "sc_id", QosRow::command, QosRow::command,
     PartitionRule::per_spacecraft, "ground", "spacecraft <id>"},
    {topic::console_request, "ffsim::OperatorRequest", "console_id", QosRow::command, QosRow::command,
     PartitionRule::none, "console", "ground"},
    {topic::console_reply, "ffsim::OperatorReply", "console_id", QosRow::command, QosRow::command,
     PartitionRule::none, "ground", "console"},
}};

// The row of a topic, or nothing for a name that is not ffsim's.
std::optional<TopicRow> find_topic(std::string_view name);

// Partition name of a spacecraft: sc/<id>.
std::string spacecraft_partition(std::uint32_t sc_id);
// Where the chief in force writes its NavState when the deputies read only the chief's (DESIGN §3, §4);
// inside sc/*, so what reads every spacecraft's partition reads it too.
inline constexpr const char* chief_partition = "sc/chief";

// An endpoint's partitions are one string, names separated by commas ("sc/2,sc/3"; "" = the default
// partition): a spacecraft reads its peers' NavState in their partitions, so never its own sample.
std::vector<std::string> split_partitions(const std::string& partitions);
std::string spacecraft_partitions(const std::vector<std::uint32_t>& sc_ids);

}  // namespace ffsim::bus
