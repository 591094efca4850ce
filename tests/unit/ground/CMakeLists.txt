# ground/segment without DDS: the archive and its watermarks (DESIGN §6).
ffsim_add_unit_test(ground_archive_test SOURCES archive_test.cpp watermark_test.cpp DEPS ffsim_archive)
# ground/segment policies, pure functions on hand-built snapshots (DESIGN §5, §7).
ffsim_add_unit_test(ground_policy_test
  SOURCES health_test.cpp chief_policy_test.cpp fuel_policy_test.cpp keep_out_test.cpp operator_command_test.cpp
          slots_test.cpp
  DEPS ffsim_ground_policy)
# ground/console's offline commands on a finished archive (DESIGN §6): query, CSV, OEM, plots.
ffsim_add_unit_test(ground_console_test
  SOURCES console/console_archive_test.cpp console/oem_test.cpp console/csv_test.cpp console/query_format_test.cpp
  DEPS ffsim_console_archive SQLite::SQLite3)
