# Sources of astro/relative, astro/formation, astro/range are appended here.
list(APPEND FFSIM_ASTRO_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/relative/relative_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/relative/cw.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/relative/ya.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/relative/nonlinear.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/relative/ss_j2.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/relative/ss_drag.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/relative/vadali_j2.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/relative/gim_alfriend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/relative/zonal_truth.cpp
)
list(APPEND FFSIM_ASTRO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/range/range.cpp)
list(APPEND FFSIM_ASTRO_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/formation/lvlh_formations.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/formation/element_formations.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/formation/element_mapping.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/formation/reference_orbit.cpp
)
