# Unit tests, mirroring the source folders (DESIGN §2, §7).
add_subdirectory(base)
add_subdirectory(astro)
add_subdirectory(services)
add_subdirectory(spacecraft)
add_subdirectory(ground)
add_subdirectory(app)
