ttlsim_module(NAME sensing SOURCES dws.cpp test_mass_sensors.cpp DEPS ttlsim::dynamics)
