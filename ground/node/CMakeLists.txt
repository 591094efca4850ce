# ffsim_ground_node: the ground's DDS shell; ffsim-ground its process.
ffsim_add_library(ffsim_ground_node SOURCES ground_node.cpp wire.cpp DEPS ffsim_archive ffsim_ground_core)
ffsim_add_executable(ffsim-ground SOURCES main.cpp DEPS ffsim_ground_node)
