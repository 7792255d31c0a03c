# The ttlsim command line. Each subcommand lives in its own cmd_*.cpp and registers itself in main.cpp.
file(GLOB TTLSIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ttlsim ${TTLSIM_APP_SOURCES})
target_include_directories(ttlsim PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ttlsim PRIVATE ttlsim::core ttlsim::io ttlsim::dsp CLI11::CLI11 spdlog::spdlog ttlsim_hdf5 SUNDIALS::arkode_shared
                                     PkgConfig::FFTW3 ttlsim_options)
target_link_libraries(ttlsim PRIVATE ttlsim::tdi ttlsim::io)
target_link_libraries(ttlsim PRIVATE ttlsim::campaign)
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD OUTPUT_VARIABLE TTLSIM_GIT_REV
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TTLSIM_GIT_REV)
  set(TTLSIM_GIT_REV "unknown")
endif()
target_compile_definitions(ttlsim PRIVATE TTLSIM_VERSION="${PROJECT_VERSION}" TTLSIM_GIT_REV="${TTLSIM_GIT_REV}"
  TTLSIM_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" TTLSIM_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
