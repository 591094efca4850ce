# ffsim_flight_core: one spacecraft's flight software as a pure step function (no DDS, no clock, no I/O).
ffsim_add_library(ffsim_flight_core SOURCES flight_core.cpp DEPS ffsim_nav ffsim_control ffsim_modes ffsim_scenario)
