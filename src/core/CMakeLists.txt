file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ttlsim_module(NAME core SOURCES ${CORE_SOURCES} DEPS Eigen3::Eigen ttlsim_random123 tomlplusplus::tomlplusplus)
