ttlsim_glob_tests(MODULE dsp DEPS ttlsim::dsp)
