#include "spacecraft/modes/mode_machine.hpp"

namespace ffsim::fsw::modes {

std::string_view to_string(Mode m) {
  switch (m) {
    case Mode::standby:
      return "standby";
    case Mode::formation_keeping:
      return "keep";
    case Mode::reconfiguring:
      return "reconfiguring";
    case Mode::safe:
      return "safe";
  }
  return "unknown";
}

bool ModeMachine::step(const ModeInputs& in) {
  if (in.commanded) mode_ = *in.commanded;
  if (in.dropped) mode_ = Mode::safe;
  bool started = false;
  if (in.guidance_version != guidance_version_) {
    if (guidance_version_ != 0 && mode_ == Mode::formation_keeping) {
      mode_ = Mode::reconfiguring;
      started = true;
      reconfigure_until_s_ = in.settle_s ? in.t_s + *in.settle_s : -1.0;
    }
    guidance_version_ = in.guidance_version;
  }
  if (mode_ == Mode::reconfiguring &&
      (in.is_chief || (reconfigure_until_s_ >= 0.0 && in.t_s >= reconfigure_until_s_)))
    mode_ = Mode::formation_keeping;
  return started;
}

void ModeMachine::arc_planned(double t_end_s) {
  if (mode_ == Mode::reconfiguring && reconfigure_until_s_ < 0.0) reconfigure_until_s_ = t_end_s;
}

std::optional<double> ModeMachine::reconfiguration_end_s() const {
  if (mode_ != Mode::reconfiguring || reconfigure_until_s_ < 0.0) return std::nullopt;
  return reconfigure_until_s_;
}

}  // namespace ffsim::fsw::modes
