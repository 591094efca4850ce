# ffsim_archive: the run archive in SQLite (DESIGN §6): schema from the IDL types, batched INSERT OR IGNORE,
# watermarks, digests. No DDS participant; it uses the bus's reflection of the IDL types.
ffsim_add_library(ffsim_archive SOURCES archive.cpp archive_columns.cpp watermark.cpp DEPS ffsim_bus ffsim_astro SQLite::SQLite3)
