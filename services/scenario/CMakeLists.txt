# services/scenario: scenario YAML → validated, resolved Scenario; the flight-software part of one spacecraft.
ffsim_add_library(ffsim_scenario
  SOURCES scenario.cpp sections.cpp flight_software.cpp yaml_reader.cpp
  DEPS ffsim_base ffsim_astro yaml-cpp)
