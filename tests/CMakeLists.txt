add_subdirectory(unit)
add_subdirectory(interop)
add_subdirectory(integration)
add_subdirectory(fault)
add_subdirectory(validation)
# The layering check of DESIGN §2 (scripts/check_layers): the tree passes, planted violations fail.
add_test(NAME check_layers_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_layers_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(check_layers_test PROPERTIES LABELS unit TIMEOUT 60)
