# The ffsim command line without a network: the `astro compare` case-file parser, and the exit code of the
# binary on a bad case file (STYLE §8: bad input → 2).
ffsim_add_unit_test(app_astro_case_yaml_test SOURCES astro_case_yaml_test.cpp DEPS ffsim_cli ffsim_validate)
# How the console finds a run (runs/<id>/run.json: newest, by id or directory).
ffsim_add_unit_test(app_run_discovery_test SOURCES run_discovery_test.cpp DEPS ffsim_cli)
# The end-of-run loss check of `ffsim run` (issue 15): missing steps per source and table, on an archive.
ffsim_add_unit_test(app_run_losses_test SOURCES run_losses_test.cpp DEPS ffsim_cli ffsim_archive)
add_test(NAME app_astro_compare_bad_case_exit2
         COMMAND sh -c "\"$0\" astro compare \"$1\"; test $? -eq 2" $<TARGET_FILE:ffsim>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/unknown_model.yaml)
add_test(NAME app_validate_unknown_case_exit2
         COMMAND sh -c "\"$0\" validate no-such-case; test $? -eq 2" $<TARGET_FILE:ffsim>)
set_tests_properties(app_astro_compare_bad_case_exit2 app_validate_unknown_case_exit2
                     PROPERTIES LABELS unit TIMEOUT 60)
# The full ch10-maintenance year of `ffsim validate` (≈ 1.5 min in Release): label validation.
ffsim_add_unit_test(app_ch10_maintenance_test SOURCES ch10_maintenance_test.cpp DEPS ffsim_validate ffsim_control
  LABEL validation TIMEOUT 900)
# `ffsim astro forces` on the demo orbit: LEO ordering and magnitudes (issue 19 item 4); the binary's --json.
ffsim_add_unit_test(app_astro_forces_test SOURCES astro_forces_test.cpp DEPS ffsim_cli)
add_test(NAME app_astro_forces_json
         COMMAND sh -c "\"$0\" --log-level warn astro forces --json \"$1\" | grep -q '\"force\":\"SRP\",\"on\":true'"
                 $<TARGET_FILE:ffsim> ${PROJECT_SOURCE_DIR}/scenarios/cases/demo-orbit-forces.yaml)
set_tests_properties(app_astro_forces_json PROPERTIES LABELS unit TIMEOUT 60)
