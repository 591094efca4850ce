# Integration: real participants over DDS, each test in its own network namespace (tests/support/isolated.sh).
ffsim_add_dds_test(bus_participant_test SOURCES bus_participant_test.cpp DEPS ffsim_bus)
ffsim_add_dds_test(run_test SOURCES run_test.cpp DEPS ffsim_archive TIMEOUT 900)
add_dependencies(run_test ffsim ffsim-world ffsim-ground ffsim-spacecraft)
# `ffsim console` offline commands (archive query, export csv/oem, plot) on the archive of a short demo run.
ffsim_add_dds_test(console_offline_test SOURCES console_offline_test.cpp
  DEPS ffsim_console_archive nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(console_offline_test ffsim ffsim-world ffsim-ground ffsim-spacecraft)
# ffsim-ground --resume on a corrupt run_info: a clear error, exit 1 (it stops before any participant).
ffsim_add_dds_test(ground_resume_test SOURCES ground_resume_test.cpp DEPS ffsim_archive TIMEOUT 60)
add_dependencies(ground_resume_test ffsim-ground)
# Rogue participants spoofing sc_ids with NaN and 1 km-off values during a run: rejected, estimates unmoved.
ffsim_add_dds_test(spoof_test SOURCES spoof_test.cpp DEPS ffsim_archive ffsim_bus TIMEOUT 300)
add_dependencies(spoof_test ffsim ffsim-world ffsim-ground ffsim-spacecraft)
# `ffsim console` live commands (status, watch, chief assign, mode, formation set, events) against a paced demo run.
ffsim_add_dds_test(console_live_test SOURCES console_live_test.cpp
  DEPS ffsim_archive ffsim_ground_policy nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(console_live_test ffsim ffsim-world ffsim-ground ffsim-spacecraft)
# The CPU-heavy end-to-end runs take turns (a starved ground lags its decision barrier past the member timeout).
set_tests_properties(run_test PROPERTIES RESOURCE_LOCK ffsim_full_speed_runs)
# scenarios/srp-differential.yaml closed loop against its SRP-free twin: the control pays for differential SRP.
ffsim_add_dds_test(srp_differential_run_test SOURCES srp_differential_run_test.cpp DEPS ffsim_archive TIMEOUT 1500
                   LABEL validation)
add_dependencies(srp_differential_run_test ffsim ffsim-world ffsim-ground ffsim-spacecraft)
set_tests_properties(srp_differential_run_test PROPERTIES RESOURCE_LOCK ffsim_full_speed_runs)
# Nothing lost, nothing hidden (issue 15): the ground SIGKILLed in a full-speed run loses no row (back-pressure);
# the archive's file system full is a non-zero exit and run.json says what is missing.
ffsim_add_dds_test(lossless_test SOURCES lossless_test.cpp
  DEPS ffsim_archive nlohmann_json::nlohmann_json TIMEOUT 900)
add_dependencies(lossless_test ffsim ffsim-world ffsim-ground ffsim-spacecraft)
set_tests_properties(lossless_test PROPERTIES RESOURCE_LOCK ffsim_full_speed_runs)
