ttlsim_module(
    NAME closedloop SOURCES spacecraft_loop.cpp DEPS ttlsim::dynamics ttlsim::sensing ttlsim::control)
