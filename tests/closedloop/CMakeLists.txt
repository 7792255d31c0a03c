ttlsim_glob_tests(MODULE closedloop DEPS ttlsim::closedloop ttlsim::dsp)
