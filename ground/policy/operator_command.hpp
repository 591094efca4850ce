#pragma once
// The operator's command language (DESIGN §5, §6): what `ffsim console` sends in OperatorRequest.text and
// what a scenario's `ground_command` event scripts, parsed in one place so both mean the same. Pure: no DDS.
// The ground executes a parsed command at its next decision step k, effective at k + 1 (DESIGN §4 item 4).
//
//   chief assign ID                 make spacecraft ID chief (chief_policy.hpp checks it is a candidate)
//   mode ID safe|keep|standby       command a spacecraft's mode (Command CMD_MODE_*, answered by CommandAck)
//   formation set [--rho M] [--rotation on|off] [--phase ID=DEG]...
//                                   new slots for every deputy (FormationGuidance, version + 1): the in-plane
//                                   size ρ in metres, formation rotation at the book's common phase rate α̇
//                                   (fuel_policy.hpp) on or off, a deputy's phase α at the effective step
//
// Tokens are separated by blanks; a bad command gives a message naming the token and what was expected.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "base/result.hpp"
#include "ground/policy/formation_snapshot.hpp"

namespace ffsim::ground {

struct ChiefAssignCommand {
  std::uint32_t sc_id = 0;
};

struct ModeCommand {
  std::uint32_t sc_id = 0;
  SpacecraftMode mode = SpacecraftMode::formation_keeping;  // safe | formation_keeping | standby
};

struct PhaseSetting {
  std::uint32_t sc_id = 0;
  double alpha_deg = 0.0;  // phase α at the effective step, degrees as given (so the text round-trips)
};

struct FormationSetCommand {
  std::optional<double> rho_m;
  std::optional<bool> rotation;
  std::vector<PhaseSetting> phases;
};

using OperatorCommand = std::variant<ChiefAssignCommand, ModeCommand, FormationSetCommand>;

// The verb of a command line ("chief assign", "mode", "formation set"), as OperatorRequest.verb carries it.
std::string verb_of(const OperatorCommand& command);

Result<OperatorCommand> parse_operator_command(std::string_view text);

// The command as a canonical line that parses back to the same command.
std::string to_text(const OperatorCommand& command);

// "safe", "keep", "standby", "reconfiguring" (Housekeeping.mode in words).
std::string_view mode_name(SpacecraftMode mode);

}  // namespace ffsim::ground
