ttlsim_glob_tests(MODULE tdi DEPS ttlsim::tdi)

# `ttlsim tdi` end to end: the test writes an HDF5 file, runs the built binary, reads its output.
ttlsim_test(NAME tdi_cli SOURCES cli_tdi.cpp DEPS ttlsim::tdi ttlsim::io LABELS unit TIMEOUT 60)
set_property(TEST tdi_cli APPEND PROPERTY ENVIRONMENT "TTLSIM_EXE=$<TARGET_FILE:ttlsim>")
