ttlsim_module(NAME instrument SOURCES instrument_noises.cpp beatnote_simulator.cpp
              DEPS ttlsim::core ttlsim::dsp ttlsim::tdi ttlsim::orbits)
