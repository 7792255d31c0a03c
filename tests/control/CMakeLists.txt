ttlsim_glob_tests(MODULE control DEPS ttlsim::control)
