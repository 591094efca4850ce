# The archive and its watermarks (DESIGN §6).
ffsim_add_unit_test(ground_archive_test SOURCES archive_test.cpp watermark_test.cpp DEPS ffsim_archive)
