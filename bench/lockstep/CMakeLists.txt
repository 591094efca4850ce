# ffsim-lockstep-bench: the full system (`ffsim run`) against a bare lockstep barrier of the same process
# count, measured side by side in one run. A program, not a Google Benchmark: it spawns DDS processes and must
# run in a private network namespace (tests/support/isolated.sh).
ffsim_add_benchmark(ffsim-lockstep-bench
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/barrier.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/full_system.cpp ${CMAKE_CURRENT_SOURCE_DIR}/processes.cpp
  DEPS ffsim_bus ffsim_scenario CLI11::CLI11 yaml-cpp SQLite::SQLite3 nlohmann_json::nlohmann_json
       fmt::fmt spdlog::spdlog)
target_compile_definitions(ffsim-lockstep-bench PRIVATE FFSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
