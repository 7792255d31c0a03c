# Campaign runner tests: unit tests (GoogleTest) and shell-driven integration tests under mpirun.
ttlsim_test(NAME campaign_keys SOURCES test_keys.cpp DEPS ttlsim::campaign LABELS unit TIMEOUT 60)
ttlsim_test(NAME campaign_spec SOURCES test_spec.cpp DEPS ttlsim::campaign LABELS unit TIMEOUT 60)
