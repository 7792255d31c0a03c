ttlsim_glob_tests(MODULE tdi DEPS ttlsim::tdi)
