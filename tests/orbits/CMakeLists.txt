ttlsim_glob_tests(MODULE orbits DEPS ttlsim::orbits TIMEOUT 120)
