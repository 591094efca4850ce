# ground/: the ground segment (DESIGN §1, §5, §6), in dependency order: the archive, the pure policies, the
# pure decision core, the operator console's offline commands, the DDS shell and the ffsim-ground process.
add_subdirectory(archive)
add_subdirectory(policy)
add_subdirectory(core)
add_subdirectory(console)
add_subdirectory(node)
