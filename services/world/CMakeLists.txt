# services/world: the plant and the clock (DESIGN §1, §4). core/ is pure (truth, sensors, actuators); node/ is
# the DDS shell and the ffsim-world process.
add_subdirectory(core)
add_subdirectory(node)
