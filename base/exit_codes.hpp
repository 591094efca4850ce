#pragma once
// Process exit codes, the same for every ffsim process (STYLE §8; README "Using ffsim").
namespace ffsim {

inline constexpr int kExitOk = 0;        // done
inline constexpr int kExitFailed = 1;    // ran and failed
inline constexpr int kExitBadInput = 2;  // bad input, nothing started
inline constexpr int kExitSafeMode = 3;  // a dropped member's safe-mode exit (DESIGN §4)

}  // namespace ffsim
