# ffsim_modes: the spacecraft's mode machine (keep, standby, safe, reconfiguring), pure.
ffsim_add_library(ffsim_modes SOURCES mode_machine.cpp)
