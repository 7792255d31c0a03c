ttlsim_glob_tests(MODULE dynamics DEPS ttlsim::dynamics)
