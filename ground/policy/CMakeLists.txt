# ffsim_ground_policy: the ground's decisions as pure functions (DESIGN §2, §5); only astro and Eigen.
ffsim_add_library(ffsim_ground_policy
  SOURCES formation_snapshot.cpp health.cpp chief_policy.cpp fuel_policy.cpp operator_command.cpp slots.cpp
          keep_out.cpp
  DEPS ffsim_astro Eigen3::Eigen)
