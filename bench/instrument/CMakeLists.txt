add_executable(bench_instrument bench_instrument.cpp)
target_link_libraries(bench_instrument PRIVATE ttlsim::instrument benchmark::benchmark ttlsim_options)
