ttlsim_glob_tests(MODULE io DEPS ttlsim::io)
