# ffsim_add_unit_test(...) lines for relative, formation, range tests.
ffsim_add_unit_test(astro_relative_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/relative/cw_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/relative/ya_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/relative/nonlinear_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/relative/ss_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/relative/j2_models_test.cpp
  DEPS ffsim_astro)
ffsim_add_unit_test(astro_range_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/range/range_test.cpp DEPS ffsim_astro)
ffsim_add_unit_test(astro_formation_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/formation/formation_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/formation/reference_orbit_test.cpp
  DEPS ffsim_astro)
ffsim_add_unit_test(astro_compare_case_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/compare/compare_case_test.cpp DEPS ffsim_astro)
ffsim_add_unit_test(astro_packed_covariance_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/packed_covariance_test.cpp DEPS ffsim_astro)
