# ttlsim-bench: whole-task benchmark. Wall and CPU time per stage, peak RSS; the
# numbers are read by people (scripts/bench.sh writes a JSON summary), never asserted.
add_executable(ttlsim-bench ttlsim_bench.cpp)
target_link_libraries(ttlsim-bench PRIVATE ttlsim::pipeline CLI11::CLI11 nlohmann_json::nlohmann_json ttlsim_options)

# Keeps the benchmark code from rotting: the short mode of scripts/bench.sh (a few hundred seconds
# of simulated time and the kernels at minimal repetitions) must run to the end and write its JSON.
add_test(NAME bench_script_short
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/bench.sh --short --build ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/bench_short.json)
set_tests_properties(bench_script_short PROPERTIES LABELS integration TIMEOUT 600)
