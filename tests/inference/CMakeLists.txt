ttlsim_glob_tests(MODULE inference DEPS ttlsim::inference TIMEOUT 120)
