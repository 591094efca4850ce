# ffsim_control: formation control cores (ch. 10 two-impulse keeping, LQR/DLQR, thruster and fuel), pure.
ffsim_add_library(ffsim_control SOURCES gve_impulsive.cpp lqr.cpp thruster.cpp DEPS ffsim_astro)
