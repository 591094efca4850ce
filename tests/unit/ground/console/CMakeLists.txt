# ground/console's offline commands on a finished archive (DESIGN §6): query, CSV, OEM, plots.
ffsim_add_unit_test(ground_console_test
  SOURCES console_archive_test.cpp oem_test.cpp csv_test.cpp query_format_test.cpp truth_relative_test.cpp
  DEPS ffsim_console_archive SQLite::SQLite3)
