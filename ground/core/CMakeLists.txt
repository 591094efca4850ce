# ffsim_ground_core: the ground's decisions of a step as one pure core (DESIGN §2, §5); no DDS, no archive.
ffsim_add_library(ffsim_ground_core SOURCES ground_core.cpp DEPS ffsim_ground_policy ffsim_scenario)
