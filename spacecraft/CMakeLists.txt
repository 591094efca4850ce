# spacecraft/: flight software (DESIGN §2), in dependency order: pure nav/ and control/, the pure flight core,
# the DDS shell and the ffsim-spacecraft process.
add_subdirectory(nav)
add_subdirectory(control)
add_subdirectory(core)
add_subdirectory(node)
