# Unit tests of spacecraft/: each test names its source and justifies its tolerance.
add_subdirectory(nav)
add_subdirectory(control)
add_subdirectory(modes)
add_subdirectory(core)
add_subdirectory(wire)
