# Sources of astro/time, astro/frames, astro/elements, astro/force, astro/propagation are appended here.
list(APPEND FFSIM_ASTRO_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/time/epoch.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/time/sun.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frames/lvlh.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frames/ecef.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/elements/anomaly.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/elements/orbital_elements.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/elements/secular.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/elements/brouwer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/elements/kepler_arc.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/elements/gve.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/force/gravity.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/force/atmosphere.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/force/drag.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/force/thrust.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/force/ephemeris.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/force/shadow.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/force/srp.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/force/third_body.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/force/force_model.cpp
)
list(APPEND FFSIM_ASTRO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/propagation/propagator.cpp)
