# ffsim_world_core: truth propagation, sensor synthesis and actuation, pure (no DDS, no I/O).
ffsim_add_library(ffsim_world_core SOURCES sensors.cpp actuators.cpp world_core.cpp DEPS ffsim_astro ffsim_scenario)
