# The ground shell's IDL ↔ core conversion (no participant is created).
ffsim_add_unit_test(ground_wire_test SOURCES wire_test.cpp DEPS ffsim_ground_node)
