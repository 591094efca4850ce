# services/: what every node stands on (bus, scenario) and the simulation service (world), in dependency order.
add_subdirectory(bus)
add_subdirectory(scenario)
add_subdirectory(world)
