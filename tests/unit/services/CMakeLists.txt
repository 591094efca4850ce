add_subdirectory(bus)
add_subdirectory(scenario)
add_subdirectory(world)
