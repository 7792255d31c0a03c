file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ttlsim_module(NAME core SOURCES ${CORE_SOURCES} DEPS Eigen3::Eigen ttlsim_random123 tomlplusplus::tomlplusplus)
# Where the shipped files (params/, data/) are found when the binary is not installed.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/data_roots.cpp PROPERTIES COMPILE_DEFINITIONS
  "TTLSIM_SOURCE_TREE=\"${PROJECT_SOURCE_DIR}\"")
