# ffsim_spacecraft_wire: the spacecraft's IDL ↔ FlightCore conversions (from_wire/to_wire); sees the generated
# IDL headers, so not a pure core.
ffsim_add_library(ffsim_spacecraft_wire SOURCES wire.cpp DEPS ffsim_flight_core ffsim_idl)
