# The fault suite (issue 15 item 7, DESIGN §7, README "Fault suite"): label `fault`. Each test is a python3
# script run in a private network and mount namespace (tests/support/isolated.sh) and its own PID namespace
# (unshare --pid --kill-child), so every process, namespace, mount and /dev/shm segment it made goes with it,
# even when CTest kills it at its TIMEOUT. Each prints its table of expected and measured outcomes.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
function(ffsim_add_fault_test name timeout)
  add_test(NAME ${name}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/support/isolated.sh unshare --pid --fork --kill-child --mount-proc
                   ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS fault TIMEOUT ${timeout} RESOURCE_LOCK ffsim_full_speed_runs
                       ENVIRONMENT "FFSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};FFSIM_BINARY_DIR=${PROJECT_BINARY_DIR}")
endfunction()
ffsim_add_fault_test(fault_net_impair 300 net_faults.py impair)
ffsim_add_fault_test(fault_partition 200 net_faults.py partition)
ffsim_add_fault_test(fault_disk_full 120 disk_full.py)
ffsim_add_fault_test(fault_kill_roles 600 kill_roles.py 20 15)
# Rows lost must be 0: back-pressure (services/bus/backpressure.hpp) holds the lockstep instead of dropping.
ffsim_add_fault_test(fault_ground_kill_full_speed 720 ground_kill_full_speed.py 1 2 3)
ffsim_add_fault_test(fault_soak 400 soak.py)
