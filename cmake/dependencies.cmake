# Every third-party dependency, found once. Debian package names are in scripts/setup.sh.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS C)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "ttlsim needs parallel HDF5 (Debian: libhdf5-openmpi-dev); found a serial build")
endif()
find_package(SUNDIALS 6 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(spdlog REQUIRED CONFIG)
find_package(tomlplusplus REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
add_library(ttlsim_random123 INTERFACE)
target_include_directories(ttlsim_random123 SYSTEM INTERFACE ${RANDOM123_INCLUDE_DIR})

add_library(ttlsim_hdf5 INTERFACE)
target_include_directories(ttlsim_hdf5 SYSTEM INTERFACE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(ttlsim_hdf5 INTERFACE ${HDF5_C_LIBRARIES} MPI::MPI_C)
target_compile_definitions(ttlsim_hdf5 INTERFACE ${HDF5_C_DEFINITIONS})

if(TTLSIM_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)
endif()
if(TTLSIM_BUILD_BENCH)
  find_package(benchmark CONFIG)
  if(NOT benchmark_FOUND)
    set(TTLSIM_BUILD_BENCH OFF)
  endif()
endif()

# Warnings and (optionally) sanitizers for our own targets only. No -ffast-math, no -march=native:
# results must be bit-reproducible on one build (docs/architecture.md, keys and determinism).
add_library(ttlsim_options INTERFACE)
# -ffp-contract=off: GCC contracts a*b + c into FMA (its default -ffp-contract=fast) wherever the target
# has FMA, i.e. inside target_clones("avx512f"), so results would depend on whether the machine has
# AVX-512 (docs/performance.md, "FMA in function clones").
target_compile_options(ttlsim_options INTERFACE -Wall -Wextra -Wpedantic -ffp-contract=off)
if(TTLSIM_SANITIZE)
  target_compile_options(ttlsim_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=undefined)
  target_link_options(ttlsim_options INTERFACE -fsanitize=address,undefined)
endif()
