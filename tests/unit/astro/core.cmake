# ffsim_add_unit_test(...) lines for time, frames, elements, force, propagation tests.
ffsim_add_unit_test(astro_time_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/time/epoch_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/time/sun_test.cpp
  DEPS ffsim_astro)
ffsim_add_unit_test(astro_elements_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/elements/orbital_elements_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/elements/brouwer_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/elements/gve_test.cpp
  DEPS ffsim_astro)
ffsim_add_unit_test(astro_force_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/force/gravity_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/force/drag_test.cpp
  DEPS ffsim_astro)
ffsim_add_unit_test(astro_propagation_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/propagation/propagator_test.cpp
  DEPS ffsim_astro)
ffsim_add_unit_test(astro_mean_elements_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/propagation/mean_elements_test.cpp
  DEPS ffsim_astro)
ffsim_add_unit_test(astro_frames_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/frames/lvlh_test.cpp
  DEPS ffsim_astro)
# The Sun/Moon ephemerides, the Earth's shadow, SRP and third bodies (issue 19 item 4).
ffsim_add_unit_test(astro_force_srp_third_body_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/force/ephemeris_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/force/shadow_srp_third_body_test.cpp
  DEPS ffsim_astro)
