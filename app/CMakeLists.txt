# app/: the `ffsim` executable (DESIGN §1), its command registry and subcommands — the only layer that may use
# spacecraft/ and ground/.
add_subdirectory(validate)
ffsim_add_library(ffsim_cli
  SOURCES cli.cpp commands.cpp topic_cmd.cpp run_cmd.cpp run_summary.cpp analyze_cmd.cpp console_cmd.cpp
          console_live.cpp run_discovery.cpp astro_cmd.cpp astro_case_yaml.cpp astro_forces.cpp validate_cmd.cpp
  DEPS ffsim_bus ffsim_scenario ffsim_archive ffsim_console_archive ffsim_ground_policy ffsim_astro CLI11::CLI11
       yaml-cpp nlohmann_json::nlohmann_json)
# The validation cases register themselves: link their objects into the executable itself (an archive would drop them).
ffsim_add_executable(ffsim SOURCES main.cpp $<TARGET_OBJECTS:ffsim_validate> DEPS ffsim_cli ffsim_control)
