# services/bus: what every node shares to be a DDS node (DESIGN §2, §3).
ffsim_add_library(ffsim_bus
  SOURCES identity.cpp topics.cpp qos.cpp participant.cpp endpoint.cpp ready.cpp
  DEPS ffsim_base ffsim_idl fastrtps fastcdr spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json)
add_dependencies(ffsim_bus ffsim_idl_reflect)

# ffsim-qosgen: the QoS table as the Fast DDS XML profile and the C header of the Cyclone probes.
ffsim_add_executable(ffsim-qosgen SOURCES qosgen.cpp DEPS ffsim_bus)
set(FFSIM_QOS_XML ${PROJECT_BINARY_DIR}/gen/qos/ffsim_profiles.xml CACHE INTERNAL "")
set(FFSIM_QOS_C_HEADER ${PROJECT_BINARY_DIR}/gen/qos/ffsim_qos_c.h CACHE INTERNAL "")
add_custom_command(
  OUTPUT ${FFSIM_QOS_XML} ${FFSIM_QOS_C_HEADER}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/gen/qos
  COMMAND ffsim-qosgen --xml ${FFSIM_QOS_XML} --c-header ${FFSIM_QOS_C_HEADER}
  DEPENDS ffsim-qosgen
  COMMENT "ffsim-qosgen: ffsim_profiles.xml and ffsim_qos_c.h from services/bus/qos_table.hpp"
  VERBATIM)
add_custom_target(ffsim_qos_generated ALL DEPENDS ${FFSIM_QOS_XML} ${FFSIM_QOS_C_HEADER})
