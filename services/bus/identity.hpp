#pragma once
// Who a participant is: its kind and id, announced in its user_data as "ffsim:<kind>=<id>" (DESIGN §3). One
// place defines the kinds, builds and parses the text, so a node can tell which participant speaks for which
// spacecraft.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ffsim::bus {

// The kinds of participant. The values are idl/common.idl's KIND_* (checked in identity.cpp), so a Ready's
// `kind` field converts by cast; `probe` is the interop test probe's, not on the wire contract.
enum class ParticipantKind : std::uint8_t {
  world = 1,
  spacecraft = 2,
  ground = 3,
  console = 4,
  tool = 5,
  probe = 6
};

// The user_data spelling: world, sc, ground, console, tool, probe.
std::string_view kind_name(ParticipantKind kind);
std::optional<ParticipantKind> kind_from_name(std::string_view name);
// The IDL value (Ready.kind, StepStatus' dropped kinds).
constexpr std::uint32_t to_wire(ParticipantKind kind) { return static_cast<std::uint32_t>(kind); }
// The kind of a wire value; nothing for a value the contract does not define.
std::optional<ParticipantKind> kind_from_wire(std::uint32_t value);

struct PeerIdentity {
  ParticipantKind kind = ParticipantKind::tool;
  std::uint32_t id = 0;
  auto operator<=>(const PeerIdentity&) const = default;
};

std::string format_identity(const PeerIdentity& who);  // "ffsim:sc=3"
std::optional<PeerIdentity> parse_identity(
    std::string_view text);  // nothing unless well formed, of a known kind

}  // namespace ffsim::bus
