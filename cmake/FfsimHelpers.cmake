# Helpers every folder uses to declare its targets in a few lines.
#   ffsim_add_library(NAME SOURCES ... [DEPS ...])
#   ffsim_add_unit_test(NAME SOURCES ... [DEPS ...] [LABEL unit] [WORKING_DIRECTORY dir])
#   ffsim_add_benchmark(NAME SOURCES ... [DEPS ...])
#   ffsim_label_needs(LABEL TARGET ...)   ffsim_add_label_targets()

set(FFSIM_WARNINGS -Wall -Wextra -Wpedantic)
if(FFSIM_WERROR)
  list(APPEND FFSIM_WARNINGS -Werror)
endif()

function(ffsim_target_defaults target)
  target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${FFSIM_WARNINGS}>)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
endfunction()

function(ffsim_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  ffsim_target_defaults(${name})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
endfunction()

function(ffsim_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  ffsim_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endfunction()

# Per CTest label, the targets its tests run, so that a preset can build one label's tests only (the sanitizer
# presets): ffsim_add_label_targets() then adds a target `ffsim_tests_<label>` per label that builds them.
function(ffsim_label_needs label)
  set_property(GLOBAL APPEND PROPERTY FFSIM_LABEL_TARGETS_${label} ${ARGN})
  set_property(GLOBAL APPEND PROPERTY FFSIM_LABELS ${label})
endfunction()

function(ffsim_add_label_targets)
  get_property(labels GLOBAL PROPERTY FFSIM_LABELS)
  list(REMOVE_DUPLICATES labels)
  foreach(label IN LISTS labels)
    get_property(targets GLOBAL PROPERTY FFSIM_LABEL_TARGETS_${label})
    add_custom_target(ffsim_tests_${label})
    add_dependencies(ffsim_tests_${label} ${targets})
  endforeach()
endfunction()

# A GoogleTest program registered with CTest under one label (unit, integration, interop, validation).
# ISOLATED: run it in a private network namespace with its own /dev/shm (tests/support/isolated.sh), for
# programs that open DDS participants.
function(ffsim_add_gtest name)
  cmake_parse_arguments(ARG "ISOLATED" "LABEL;TIMEOUT" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  ffsim_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
    # GCC 12 at -O1 with sanitizer instrumentation warns falsely inside libstdc++'s <regex> (run_test.cpp:
    # -Wmaybe-uninitialized on std::function in _NFA::_M_insert_subexpr_begin); the ci preset keeps the warning.
    target_compile_options(${name} PRIVATE -Wno-maybe-uninitialized)
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  if(ARG_ISOLATED)
    add_test(NAME ${name} COMMAND ${PROJECT_SOURCE_DIR}/tests/support/isolated.sh $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  ffsim_label_needs(${ARG_LABEL} ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
                                          ENVIRONMENT "FFSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};FFSIM_BINARY_DIR=${PROJECT_BINARY_DIR}")
endfunction()

# Unit tests: no network, label `unit` unless told otherwise.
function(ffsim_add_unit_test name)
  cmake_parse_arguments(ARG "" "LABEL" "" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  ffsim_add_gtest(${name} LABEL ${ARG_LABEL} ${ARG_UNPARSED_ARGUMENTS})
endfunction()

# Tests that open DDS participants: isolated, label `integration` unless told otherwise.
function(ffsim_add_dds_test name)
  cmake_parse_arguments(ARG "" "LABEL" "" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL integration)
  endif()
  ffsim_add_gtest(${name} ISOLATED LABEL ${ARG_LABEL} ${ARG_UNPARSED_ARGUMENTS})
endfunction()

function(ffsim_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  ffsim_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()

