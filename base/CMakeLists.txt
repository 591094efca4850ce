# base: what every layer stands on (DESIGN §2): Result and Error, FFSIM_ASSERT, the boundary exceptions, exit
# codes, logging set-up, stop signals and the teardown deadline. No DDS, no physics.
ffsim_add_library(ffsim_base
  SOURCES logging.cpp stop_signals.cpp teardown_deadline.cpp
  DEPS tl::expected fmt::fmt spdlog::spdlog CLI11::CLI11)
