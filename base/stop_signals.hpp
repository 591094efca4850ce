#pragma once
// SIGINT and SIGTERM as a flag: every ffsim process stops cleanly by polling it.
#include <atomic>

namespace ffsim {

// Installs the handlers (which only set the flag) and returns the flag.
const std::atomic<bool>& install_stop_signals();

}  // namespace ffsim
