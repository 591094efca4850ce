add_subdirectory(astro)
add_subdirectory(lockstep)
