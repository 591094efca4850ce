# ffsim_world_node: the world's DDS shell; ffsim-world its process.
ffsim_add_library(ffsim_world_node SOURCES world_node.cpp wire.cpp intake.cpp DEPS ffsim_world_core ffsim_bus)
ffsim_add_executable(ffsim-world SOURCES main.cpp DEPS ffsim_world_node)
