add_executable(bench_inference bench_inference.cpp)
target_include_directories(bench_inference PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_inference PRIVATE ttlsim::inference benchmark::benchmark ttlsim_options)
