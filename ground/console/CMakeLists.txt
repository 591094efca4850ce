# ground/console: the operator console's offline commands on a finished run archive (DESIGN §6): read-only
# queries, CSV and CCSDS OEM export, PNG plots through gnuplot. No DDS; the live commands and the
# `ffsim console` CLI build on this library.
ffsim_add_library(ffsim_console_archive
  SOURCES console_archive.cpp console_plot.cpp archive_data.cpp truth_relative.cpp query_format.cpp csv.cpp
          oem.cpp gnuplot.cpp detail/output.cpp
  DEPS ffsim_archive ffsim_scenario ffsim_astro nlohmann_json::nlohmann_json yaml-cpp fmt::fmt)
