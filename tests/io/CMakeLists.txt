ttlsim_glob_tests(MODULE io DEPS ttlsim::io)
# MPI_Init allocates inside Open MPI for good: this test is "mpi", not "unit", so the sanitizer pass
# (ctest -L unit with leak detection) does not report Open MPI's own allocations.
set_tests_properties(io_mpio PROPERTIES LABELS mpi)
