# The ffsim command line without a network: the `astro compare` case-file parser, and the exit code of the
# binary on a bad case file (STYLE §8: bad input → 2).
ffsim_add_unit_test(launcher_astro_case_yaml_test SOURCES astro_case_yaml_test.cpp DEPS ffsim_cli)
ffsim_add_unit_test(launcher_compare_case_test SOURCES compare_case_test.cpp DEPS ffsim_astro)
# How the console finds a run (runs/<id>/run.json: newest, by id or directory).
ffsim_add_unit_test(launcher_run_discovery_test SOURCES run_discovery_test.cpp DEPS ffsim_cli)
add_test(NAME launcher_astro_compare_bad_case_exit2
         COMMAND sh -c "\"$0\" astro compare \"$1\"; test $? -eq 2" $<TARGET_FILE:ffsim>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/unknown_model.yaml)
add_test(NAME launcher_validate_unknown_case_exit2
         COMMAND sh -c "\"$0\" validate no-such-case; test $? -eq 2" $<TARGET_FILE:ffsim>)
set_tests_properties(launcher_astro_compare_bad_case_exit2 launcher_validate_unknown_case_exit2
                     PROPERTIES LABELS unit TIMEOUT 60)
