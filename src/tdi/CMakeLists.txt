ttlsim_module(
    NAME tdi SOURCES delays.cpp combination.cpp intermediary.cpp michelson.cpp DEPS ttlsim::core ttlsim::dsp)
