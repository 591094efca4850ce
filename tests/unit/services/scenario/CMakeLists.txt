# services/scenario: loader, validation messages, --set overrides, design resolution, flight-software part.
ffsim_add_unit_test(scenario_test SOURCES scenario_test.cpp DEPS ffsim_scenario)
ffsim_add_unit_test(scenario_fsw_test SOURCES flight_software_test.cpp DEPS ffsim_scenario)
