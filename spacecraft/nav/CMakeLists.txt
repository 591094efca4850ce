# ffsim_nav: onboard navigation, pure (no DDS, no I/O, no logging). Filters and measurement models are
# templates over the state size (headers); the navigators and helpers are compiled here.
ffsim_add_library(ffsim_nav
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/filters/chi2_gate.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/filters/process_noise.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/measurements/gnss.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/relative_prediction.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/rereference.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/absolute_filter.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/relative_navigator.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/formation_navigator.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/relative_estimator.cpp
  DEPS ffsim_astro)
