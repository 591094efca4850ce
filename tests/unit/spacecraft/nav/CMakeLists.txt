# Unit tests of spacecraft/nav (mirrors spacecraft/nav/...): each names its source and justifies its tolerance.
ffsim_add_unit_test(nav_filters_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/filters/chi2_gate_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/filters/kalman_test.cpp
  DEPS ffsim_nav)
ffsim_add_unit_test(nav_measurements_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/measurements/measurements_test.cpp
  DEPS ffsim_nav)
ffsim_add_unit_test(nav_rereference_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/rereference_test.cpp
  DEPS ffsim_nav)
ffsim_add_unit_test(nav_relative_navigator_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/relative_navigator_test.cpp
  DEPS ffsim_nav)
ffsim_add_unit_test(nav_formation_navigator_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/formation_navigator_test.cpp
  DEPS ffsim_nav)
ffsim_add_unit_test(nav_relative_estimator_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/relative_estimator_test.cpp
  DEPS ffsim_nav)
