ttlsim_glob_tests(MODULE sensing DEPS ttlsim::sensing)
