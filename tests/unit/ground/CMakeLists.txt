# Unit tests of ground/, without DDS.
add_subdirectory(archive)
add_subdirectory(policy)
add_subdirectory(core)
add_subdirectory(node)
add_subdirectory(console)
