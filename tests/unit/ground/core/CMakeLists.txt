# The ground's decision core on hand-built snapshots (DESIGN §4 item 4, §5).
ffsim_add_unit_test(ground_core_test SOURCES ground_core_test.cpp DEPS ffsim_ground_core)
