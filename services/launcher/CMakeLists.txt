# ffsim: the one executable (DESIGN §1), its command registry and subcommands.
# ffsim_cli_common: the command-line conventions every ffsim process shares (exit codes, --log-level, logging).
ffsim_add_library(ffsim_cli_common SOURCES cli.cpp DEPS ffsim_bus CLI11::CLI11 spdlog::spdlog)
ffsim_add_library(ffsim_cli
  SOURCES commands.cpp topic_cmd.cpp run_cmd.cpp run_summary.cpp analyze_cmd.cpp
  DEPS ffsim_cli_common ffsim_scenario ffsim_archive nlohmann_json::nlohmann_json)
# ffsim console: offline (archive query, export csv/oem, plot), live (status, watch, requests to the ground, events),
# and the run discovery both use.
target_sources(ffsim_cli PRIVATE console_cmd.cpp console_live.cpp run_discovery.cpp)
target_link_libraries(ffsim_cli PUBLIC ffsim_console_archive ffsim_ground_policy)
target_sources(ffsim_cli PRIVATE astro_cmd.cpp astro_case_yaml.cpp validate_cmd.cpp)  # astro compare, validate
target_link_libraries(ffsim_cli PUBLIC ffsim_astro yaml-cpp)
# The validation cases register themselves: link their objects into the executable itself (an archive would drop them).
ffsim_add_executable(ffsim SOURCES main.cpp $<TARGET_OBJECTS:ffsim_validate> DEPS ffsim_cli ffsim_control)
