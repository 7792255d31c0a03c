add_executable(bench_tdi bench_tdi.cpp)
target_link_libraries(bench_tdi PRIVATE ttlsim::tdi benchmark::benchmark ttlsim_options)
