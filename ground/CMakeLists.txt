# ground/: the ground segment (DESIGN §1, §5, §6). segment/ holds its DDS-free parts.
ffsim_add_library(ffsim_archive
  SOURCES segment/archive.cpp segment/archive_columns.cpp segment/watermark.cpp
  DEPS ffsim_bus SQLite::SQLite3)
# The ground policies: pure, no DDS and no I/O (DESIGN §2, §5); only astro and Eigen.
ffsim_add_library(ffsim_ground_policy
  SOURCES segment/formation_snapshot.cpp segment/health.cpp segment/chief_policy.cpp segment/fuel_policy.cpp
          segment/operator_command.cpp segment/slots.cpp
          segment/keep_out.cpp
  DEPS ffsim_astro Eigen3::Eigen)
ffsim_add_library(ffsim_ground_node SOURCES ground_node.cpp DEPS ffsim_archive ffsim_ground_policy ffsim_scenario ffsim_bus)
ffsim_add_executable(ffsim-ground SOURCES main.cpp DEPS ffsim_ground_node ffsim_cli_common)
add_subdirectory(console)  # ffsim_console_archive: the console's offline archive commands
