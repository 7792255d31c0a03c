ttlsim_test(NAME core_indexing SOURCES test_indexing.cpp DEPS ttlsim::core)
