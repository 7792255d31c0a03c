add_executable(bench_closedloop bench_closedloop.cpp)
target_link_libraries(bench_closedloop PRIVATE ttlsim::closedloop ttlsim::instrument benchmark::benchmark ttlsim_options)
target_compile_definitions(bench_closedloop PRIVATE TTLSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
