# Unit tests of ground/, without DDS.
add_subdirectory(archive)
add_subdirectory(policy)
add_subdirectory(console)
