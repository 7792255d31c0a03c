add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE ttlsim::dynamics benchmark::benchmark ttlsim_options)
