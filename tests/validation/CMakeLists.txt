# Published results reproduced (DESIGN §7): `ffsim validate all` exits 1 if any row is out of tolerance.
add_test(NAME validation_ffsim_validate_all COMMAND $<TARGET_FILE:ffsim> validate all --json)
set_tests_properties(validation_ffsim_validate_all PROPERTIES LABELS validation TIMEOUT 900)
# Navigation accuracy of the demo (issue 5): 15 real runs (seeds 1–5 × ranging on/off × EKF/UKF), from the archive.
ffsim_add_dds_test(nav_accuracy_test SOURCES nav_accuracy_test.cpp DEPS nlohmann_json::nlohmann_json
  LABEL validation TIMEOUT 900)
add_dependencies(nav_accuracy_test ffsim ffsim-world ffsim-ground ffsim-spacecraft)
set_tests_properties(nav_accuracy_test PROPERTIES RESOURCE_LOCK ffsim_full_speed_runs)
# Fuel balancing by chief rotation: scenarios/leader-follower.yaml with and without, and the decline on a PCO.
ffsim_add_dds_test(fuel_balancing_test SOURCES fuel_balancing_test.cpp DEPS nlohmann_json::nlohmann_json
  LABEL validation TIMEOUT 900)
add_dependencies(fuel_balancing_test ffsim ffsim-world ffsim-ground ffsim-spacecraft)
set_tests_properties(fuel_balancing_test PROPERTIES RESOURCE_LOCK ffsim_full_speed_runs)
# Every scenarios/cases/*.yaml against the result its README row claims (tolerances in the test).
ffsim_add_gtest(shipped_cases_test SOURCES shipped_cases_test.cpp DEPS ffsim_cli ffsim_validate LABEL validation
  TIMEOUT 300)
