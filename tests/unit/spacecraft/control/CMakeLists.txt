# Unit tests of spacecraft/control (ch. 10 formation control, LQR, thruster and fuel).
ffsim_add_unit_test(control_unit_test SOURCES thruster_test.cpp lqr_test.cpp gve_impulsive_test.cpp DEPS ffsim_control)
