add_executable(bench_control bench_control.cpp)
target_link_libraries(bench_control PRIVATE ttlsim::control benchmark::benchmark ttlsim_options)
target_compile_definitions(bench_control PRIVATE TTLSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
