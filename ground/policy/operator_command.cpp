#include "ground/policy/operator_command.hpp"

#include <charconv>
#include <cmath>

#include <fmt/core.h>

namespace ffsim::ground {
namespace {

std::vector<std::string_view> tokens_of(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < text.size() && text[j] != ' ' && text[j] != '\t') ++j;
    if (j > i) out.push_back(text.substr(i, j - i));
    i = j;
  }
  return out;
}

tl::unexpected<Error> bad(std::string message) { return make_error(ErrorCode::invalid_argument, message); }

Result<std::uint32_t> sc_id_of(std::string_view token) {
  std::uint32_t id = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), id);
  if (ec != std::errc{} || end != token.data() + token.size() || id == 0)
    return bad(fmt::format("'{}' is not a spacecraft id (a positive integer)", token));
  return id;
}

Result<double> number_of(std::string_view token, std::string_view what) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc{} || end != token.data() + token.size() || !std::isfinite(v))
    return bad(fmt::format("{}: '{}' is not a number", what, token));
  return v;
}

Result<OperatorCommand> parse_formation_set(const std::vector<std::string_view>& t) {
  FormationSetCommand c;
  for (std::size_t i = 2; i < t.size(); i += 2) {
    const auto option = t[i];
    if (i + 1 >= t.size()) return bad(fmt::format("formation set: {} needs a value", option));
    const auto value = t[i + 1];
    if (option == "--rho") {
      auto rho = number_of(value, "formation set --rho");
      if (!rho) return tl::unexpected(rho.error());
      if (*rho <= 0.0) return bad(fmt::format("formation set --rho: {} m is not positive", *rho));
      c.rho_m = *rho;
    } else if (option == "--rotation") {
      if (value != "on" && value != "off")
        return bad(fmt::format("formation set --rotation: '{}' is not on or off", value));
      c.rotation = value == "on";
    } else if (option == "--phase") {
      const auto eq = value.find('=');
      if (eq == std::string_view::npos)
        return bad(fmt::format("formation set --phase: '{}' is not ID=DEG", value));
      auto id = sc_id_of(value.substr(0, eq));
      if (!id) return tl::unexpected(Error{id.error().code, "formation set --phase: " + id.error().message});
      auto deg = number_of(value.substr(eq + 1), "formation set --phase");
      if (!deg) return tl::unexpected(deg.error());
      for (const auto& p : c.phases)
        if (p.sc_id == *id) return bad(fmt::format("formation set --phase: sc {} named twice", *id));
      c.phases.push_back({*id, *deg});
    } else {
      return bad(
          fmt::format("formation set: unknown option '{}' (expected --rho, --rotation or --phase)", option));
    }
  }
  if (!c.rho_m && !c.rotation && c.phases.empty())
    return bad("formation set: nothing to set (give --rho, --rotation or --phase)");
  return c;
}

}  // namespace

std::string_view mode_name(SpacecraftMode mode) {
  switch (mode) {
    case SpacecraftMode::standby:
      return "standby";
    case SpacecraftMode::formation_keeping:
      return "keep";
    case SpacecraftMode::reconfiguring:
      return "reconfiguring";
    case SpacecraftMode::safe:
      return "safe";
  }
  return "unknown";
}

std::string verb_of(const OperatorCommand& command) {
  struct {
    std::string operator()(const ChiefAssignCommand&) const { return "chief assign"; }
    std::string operator()(const ModeCommand&) const { return "mode"; }
    std::string operator()(const FormationSetCommand&) const { return "formation set"; }
  } v;
  return std::visit(v, command);
}

Result<OperatorCommand> parse_operator_command(std::string_view text) {
  const auto t = tokens_of(text);
  if (t.empty()) return bad("empty command (expected chief assign, mode or formation set)");
  if (t[0] == "chief") {
    if (t.size() < 2 || t[1] != "assign") return bad("chief: expected 'chief assign ID'");
    if (t.size() != 3) return bad("chief assign: expected exactly one spacecraft id");
    auto id = sc_id_of(t[2]);
    if (!id) return tl::unexpected(Error{id.error().code, "chief assign: " + id.error().message});
    return ChiefAssignCommand{*id};
  }
  if (t[0] == "mode") {
    if (t.size() != 3) return bad("mode: expected 'mode ID safe|keep|standby'");
    auto id = sc_id_of(t[1]);
    if (!id) return tl::unexpected(Error{id.error().code, "mode: " + id.error().message});
    ModeCommand c{*id};
    if (t[2] == "safe") {
      c.mode = SpacecraftMode::safe;
    } else if (t[2] == "keep") {
      c.mode = SpacecraftMode::formation_keeping;
    } else if (t[2] == "standby") {
      c.mode = SpacecraftMode::standby;
    } else {
      return bad(fmt::format("mode: '{}' is not safe, keep or standby", t[2]));
    }
    return c;
  }
  if (t[0] == "formation") {
    if (t.size() < 2 || t[1] != "set") return bad("formation: expected 'formation set OPTIONS'");
    return parse_formation_set(t);
  }
  return bad(fmt::format("unknown command '{}' (expected chief assign, mode or formation set)", t[0]));
}

std::string to_text(const OperatorCommand& command) {
  struct {
    std::string operator()(const ChiefAssignCommand& c) const {
      return fmt::format("chief assign {}", c.sc_id);
    }
    std::string operator()(const ModeCommand& c) const {
      return fmt::format("mode {} {}", c.sc_id, mode_name(c.mode));
    }
    std::string operator()(const FormationSetCommand& c) const {
      std::string s = "formation set";
      if (c.rho_m) s += fmt::format(" --rho {}", *c.rho_m);
      if (c.rotation) s += fmt::format(" --rotation {}", *c.rotation ? "on" : "off");
      for (const auto& p : c.phases) s += fmt::format(" --phase {}={}", p.sc_id, p.alpha_deg);
      return s;
    }
  } v;
  return std::visit(v, command);
}

}  // namespace ffsim::ground
