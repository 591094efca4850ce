# The ground policies, pure functions on hand-built snapshots (DESIGN §5, §7).
ffsim_add_unit_test(ground_policy_test
  SOURCES health_test.cpp chief_policy_test.cpp fuel_policy_test.cpp keep_out_test.cpp operator_command_test.cpp
          slots_test.cpp
  DEPS ffsim_ground_policy)
