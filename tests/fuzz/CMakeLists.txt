# libFuzzer targets (issue 15 item 6), built with the `fuzz` preset (clang, ASan and UBSan). Each target has a
# CTest test with label fuzz-smoke: its committed regression inputs, then FFSIM_FUZZ_SECONDS of fuzzing from
# its seed corpora (tests/fuzz/run_fuzzer.sh). Run one longer: build-fuzz/fuzz/fuzz_scenario -max_total_time=3600 DIR
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FFSIM_FUZZ needs clang (libFuzzer): use the `fuzz` preset")
endif()
set(FFSIM_FUZZ_SECONDS 15 CACHE STRING "Seconds of fuzzing per target in the fuzz-smoke tests")

function(ffsim_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;SEEDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  ffsim_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  add_test(NAME ${name}_smoke
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${name}> ${FFSIM_FUZZ_SECONDS}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name} ${ARG_SEEDS})
  set_tests_properties(${name}_smoke PROPERTIES LABELS fuzz-smoke TIMEOUT 300
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endfunction()

ffsim_add_fuzzer(fuzz_scenario SOURCES fuzz_scenario.cpp DEPS ffsim_scenario
  SEEDS ${PROJECT_SOURCE_DIR}/scenarios)
ffsim_add_fuzzer(fuzz_compare_case SOURCES fuzz_compare_case.cpp DEPS ffsim_cli
  SEEDS ${PROJECT_SOURCE_DIR}/scenarios/cases)
ffsim_add_fuzzer(fuzz_operator_command SOURCES fuzz_operator_command.cpp DEPS ffsim_ground_policy
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/operator_command)
ffsim_add_fuzzer(fuzz_archive_query SOURCES fuzz_archive_query.cpp DEPS ffsim_archive
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/archive_query)

# The sample handlers of the three nodes (issue 15 item 6): records of (topic, CDR payload or field values)
# through each node's intake into its core (tests/fuzz/sample_input.hpp). Their templates and seeds come from
# a few real steps of scenarios/demo.yaml (demo_run.*); fuzz_make_seeds wrote tests/fuzz/corpus/*_intake.
add_library(ffsim_fuzz_demo STATIC demo_run.cpp)
ffsim_target_defaults(ffsim_fuzz_demo)
target_compile_definitions(ffsim_fuzz_demo PUBLIC FFSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ffsim_fuzz_demo PUBLIC ffsim_world_node ffsim_spacecraft_node ffsim_ground_node)
ffsim_add_fuzzer(fuzz_world_intake SOURCES fuzz_world_intake.cpp DEPS ffsim_fuzz_demo
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/world_intake)
ffsim_add_fuzzer(fuzz_spacecraft_intake SOURCES fuzz_spacecraft_intake.cpp DEPS ffsim_fuzz_demo
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/spacecraft_intake)
ffsim_add_fuzzer(fuzz_ground_intake SOURCES fuzz_ground_intake.cpp DEPS ffsim_fuzz_demo
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/ground_intake)
add_executable(fuzz_make_seeds make_seeds.cpp)
ffsim_target_defaults(fuzz_make_seeds)
target_link_libraries(fuzz_make_seeds PRIVATE ffsim_fuzz_demo)
set_target_properties(fuzz_make_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
