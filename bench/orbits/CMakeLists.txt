# τ and τ̇ of the six links for one day at 16 Hz, per orbit kind (docs/physics-model/orbits.md).
add_executable(bench_orbits bench_orbits.cpp)
target_link_libraries(bench_orbits PRIVATE ttlsim::orbits benchmark::benchmark ttlsim_options)
target_compile_definitions(bench_orbits PRIVATE TTLSIM_SHARED_DIR="${TTLSIM_SHARED_DIR}")
