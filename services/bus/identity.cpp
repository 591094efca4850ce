#include "services/bus/identity.hpp"

#include <array>
#include <charconv>
#include <utility>

#include <fmt/core.h>

#include "common.h"

namespace ffsim::bus {
namespace {
static_assert(to_wire(ParticipantKind::world) == ffsim::KIND_WORLD);
static_assert(to_wire(ParticipantKind::spacecraft) == ffsim::KIND_SPACECRAFT);
static_assert(to_wire(ParticipantKind::ground) == ffsim::KIND_GROUND);
static_assert(to_wire(ParticipantKind::console) == ffsim::KIND_CONSOLE);
static_assert(to_wire(ParticipantKind::tool) == ffsim::KIND_TOOL);

constexpr std::array<std::pair<ParticipantKind, std::string_view>, 6> kNames = {{
    {ParticipantKind::world, "world"},
    {ParticipantKind::spacecraft, "sc"},
    {ParticipantKind::ground, "ground"},
    {ParticipantKind::console, "console"},
    {ParticipantKind::tool, "tool"},
    {ParticipantKind::probe, "probe"},
}};
}  // namespace

std::string_view kind_name(ParticipantKind kind) {
  for (const auto& [k, name] : kNames) {
    if (k == kind) return name;
  }
  return "unknown";
}

std::optional<ParticipantKind> kind_from_name(std::string_view name) {
  for (const auto& [k, n] : kNames) {
    if (n == name) return k;
  }
  return std::nullopt;
}

std::optional<ParticipantKind> kind_from_wire(std::uint32_t value) {
  for (const auto& [k, name] : kNames) {
    if (to_wire(k) == value && k != ParticipantKind::probe) return k;
  }
  return std::nullopt;
}

std::string format_identity(const PeerIdentity& who) {
  return fmt::format("ffsim:{}={}", kind_name(who.kind), who.id);
}

std::optional<PeerIdentity> parse_identity(std::string_view text) {
  constexpr std::string_view prefix = "ffsim:";
  if (!text.starts_with(prefix)) return std::nullopt;
  text.remove_prefix(prefix.size());
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) return std::nullopt;
  const auto kind = kind_from_name(text.substr(0, eq));
  if (!kind) return std::nullopt;
  PeerIdentity who{*kind, 0};
  const auto digits = text.substr(eq + 1);
  if (digits.empty()) return std::nullopt;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), who.id);
  if (ec != std::errc{} || end != digits.data() + digits.size()) return std::nullopt;
  return who;
}

}  // namespace ffsim::bus
