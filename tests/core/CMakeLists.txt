ttlsim_glob_tests(MODULE core DEPS ttlsim::core)
