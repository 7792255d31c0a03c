add_executable(bench_instrument bench_instrument.cpp)
target_link_libraries(bench_instrument PRIVATE ttlsim::instrument benchmark::benchmark ttlsim_options)
target_compile_definitions(bench_instrument PRIVATE TTLSIM_SHARED_DIR="${TTLSIM_SHARED_DIR}")
