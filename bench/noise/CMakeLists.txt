# Noise generation throughput (white and shaped) for one day at the physics rate.
add_executable(bench_noise bench_noise.cpp)
target_link_libraries(bench_noise PRIVATE ttlsim::core benchmark::benchmark ttlsim_options)
