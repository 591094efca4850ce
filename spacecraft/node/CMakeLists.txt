# ffsim_spacecraft_node: the flight software's DDS shell; ffsim-spacecraft its process.
ffsim_add_library(ffsim_spacecraft_node SOURCES spacecraft_node.cpp intake.cpp DEPS ffsim_spacecraft_wire ffsim_bus)
ffsim_add_executable(ffsim-spacecraft SOURCES main.cpp DEPS ffsim_spacecraft_node)
