# astro: pure astrodynamics, no DDS and no I/O (DESIGN §2). Each part lists its sources in its own file.
set(FFSIM_ASTRO_SOURCES "")
include(${CMAKE_CURRENT_SOURCE_DIR}/core.cmake)      # time, frames, elements, mean/osculating, force, propagation
include(${CMAKE_CURRENT_SOURCE_DIR}/relative.cmake)  # relative models, formation design, range geometry
include(${CMAKE_CURRENT_SOURCE_DIR}/compare.cmake)   # model comparison against a numerical truth
ffsim_add_library(ffsim_astro
  SOURCES ${FFSIM_ASTRO_SOURCES}
  DEPS ffsim_base Eigen3::Eigen SUNDIALS::cvode_shared)
