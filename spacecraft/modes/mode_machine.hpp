#pragma once
// The spacecraft's mode machine (DESIGN §4): standby, formation keeping ("keep"), reconfiguring, safe.
// At the start of each step, in this order:
//   1. a ground command effective now sets its mode (of several, the caller passes the last one's);
//   2. dropped by the world → safe, whatever was commanded;
//   3. a guidance version other than the one last seen (not the first one) while keeping → reconfiguring:
//      the caller starts a fresh arc toward the new slot (step() returns true);
//   4. reconfiguring → keep: at once for the chief (the reference keeps no slot), otherwise when the first arc
//      planned toward the new slot ends (arc_planned), or, for a law that plans no arc, settle_s after the
//      reconfiguration began.
// Standby and safe are left only by a command. Pure: no clock, no I/O; flight_core.cpp drives it.
#include <cstdint>
#include <optional>
#include <string_view>

namespace ffsim::fsw::modes {

// Values as idl/tm.idl MODE_* (spacecraft/wire checks each one).
enum class Mode : std::uint8_t { standby = 0, formation_keeping = 1, reconfiguring = 2, safe = 3 };
// "standby", "keep", "reconfiguring", "safe" (the words of the ground's mode_name and the console).
std::string_view to_string(Mode m);

struct ModeInputs {
  double t_s = 0.0;                    // t_k
  std::optional<Mode> commanded;       // the mode of the last ground command effective at this step
  bool dropped = false;                // the world dropped us
  std::uint32_t guidance_version = 0;  // FormationGuidance version in force (0: none yet)
  bool is_chief = false;               // we are the chief in force
  std::optional<double> settle_s;      // a law that plans no arc (LQR): how long a reconfiguration lasts
};

class ModeMachine {
 public:
  explicit ModeMachine(Mode initial = Mode::formation_keeping) : mode_(initial) {}

  // The step's transitions (1–4 above). True when a reconfiguration starts at this step.
  bool step(const ModeInputs& in);
  // The controller planned an arc toward the slot ending at t_end_s: the first one of a reconfiguration
  // fixes when it ends; later ones (and any outside a reconfiguration) do not.
  void arc_planned(double t_end_s);

  Mode mode() const { return mode_; }
  bool thrusting() const { return mode_ == Mode::formation_keeping || mode_ == Mode::reconfiguring; }
  // When the reconfiguration in progress ends (s); nullopt until that is known.
  std::optional<double> reconfiguration_end_s() const;

 private:
  Mode mode_;
  std::uint32_t guidance_version_ = 0;  // the version last seen
  double reconfigure_until_s_ = -1.0;   // < 0: not known yet
};

}  // namespace ffsim::fsw::modes
