# services/bus without a network: identities, the step buffer, the QoS and topic tables, the generated XML
# profile, the loopback check, the reflection helpers.
ffsim_add_unit_test(bus_identity_test SOURCES identity_test.cpp DEPS ffsim_bus)
ffsim_add_unit_test(bus_step_buffer_test SOURCES step_buffer_test.cpp DEPS ffsim_bus)
ffsim_add_unit_test(bus_qos_test SOURCES qos_test.cpp DEPS ffsim_bus)
ffsim_add_unit_test(bus_reflect_test SOURCES reflect_test.cpp DEPS ffsim_bus)
target_compile_definitions(bus_qos_test PRIVATE FFSIM_QOS_XML="${FFSIM_QOS_XML}")
add_dependencies(bus_qos_test ffsim_qos_generated)
# What a source keeps past the ArchiveWatermark: never dropped by itself, full() and counted losses; the
# world's back-pressure arithmetic (issue 15 item 1).
ffsim_add_unit_test(bus_recorder_test SOURCES recorder_test.cpp DEPS ffsim_bus)
