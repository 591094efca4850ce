add_subdirectory(unit)
add_subdirectory(interop)
add_subdirectory(integration)
add_subdirectory(fault)
add_subdirectory(validation)
# The layering check of DESIGN §2 (scripts/check_layers): the tree passes, planted violations fail.
add_test(NAME check_layers_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_layers_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(check_layers_test PROPERTIES LABELS unit TIMEOUT 60)
# What the script-driven tests run, besides the GoogleTest programs (which register themselves): one target
# `ffsim_tests_<label>` per label builds all of a label's tests (the asan and tsan presets build only those).
ffsim_label_needs(unit ffsim)
if(FFSIM_BUILD_INTEROP)
  ffsim_label_needs(interop ffsim ffsim-probe-fast ffsim-probe-cyclone)
endif()
ffsim_label_needs(validation ffsim)
ffsim_add_label_targets()
