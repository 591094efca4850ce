# Unit tests of spacecraft/: each test names its source and justifies its tolerance.
add_subdirectory(nav)
include(${CMAKE_CURRENT_SOURCE_DIR}/control.cmake OPTIONAL)
ffsim_add_unit_test(flight_core_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/flight_core_test.cpp
  DEPS ffsim_flight_core)
