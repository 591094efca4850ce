# spacecraft/: flight software (DESIGN §2), in dependency order: pure nav/, control/ and modes/, the pure
# flight core, its wire conversions, the DDS shell and the ffsim-spacecraft process.
add_subdirectory(nav)
add_subdirectory(control)
add_subdirectory(modes)
add_subdirectory(core)
add_subdirectory(wire)
add_subdirectory(node)
