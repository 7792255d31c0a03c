# ttlsim_module(NAME <m> SOURCES <files...> [DEPS <targets...>])
#   Defines the static library ttlsim_<m> (alias ttlsim::<m>) for the module folder src/<m>.
function(ttlsim_module)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS" ${ARGN})
  add_library(ttlsim_${ARG_NAME} STATIC ${ARG_SOURCES})
  add_library(ttlsim::${ARG_NAME} ALIAS ttlsim_${ARG_NAME})
  target_include_directories(ttlsim_${ARG_NAME} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(ttlsim_${ARG_NAME} PUBLIC ${ARG_DEPS} ttlsim_options)
endfunction()

# ttlsim_test(NAME <n> SOURCES <files...> DEPS <targets...> [LABELS unit|integration|mpi|slurm|figures]
#             [TIMEOUT seconds])
#   One GoogleTest executable = one ctest entry with a label and a timeout (default 120 s).
function(ttlsim_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(test_${ARG_NAME} ${ARG_SOURCES})
  target_include_directories(test_${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(test_${ARG_NAME} PRIVATE ${ARG_DEPS} GTest::gtest_main ttlsim_options)
  add_test(NAME ${ARG_NAME} COMMAND test_${ARG_NAME})
  if("unit" IN_LIST ARG_LABELS)
    set_property(GLOBAL APPEND PROPERTY TTLSIM_UNIT_TEST_TARGETS test_${ARG_NAME})
  endif()
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "TTLSIM_SHARED_DIR=${TTLSIM_SHARED_DIR};TTLSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# ttlsim_glob_tests(MODULE <m> DEPS <targets...> [LABELS ...] [TIMEOUT s])
#   Every tests/<m>/test_<stem>.cpp becomes its own ctest entry <m>_<stem> (used in folders that
#   several people add to, so nobody has to edit a shared list).
function(ttlsim_glob_tests)
  cmake_parse_arguments(ARG "" "MODULE;TIMEOUT" "DEPS;LABELS" ${ARGN})
  file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
  foreach(f IN LISTS files)
    get_filename_component(stem ${f} NAME_WE)
    string(REGEX REPLACE "^test_" "" stem ${stem})
    ttlsim_test(NAME ${ARG_MODULE}_${stem} SOURCES ${f} DEPS ${ARG_DEPS} LABELS ${ARG_LABELS}
                TIMEOUT ${ARG_TIMEOUT})
  endforeach()
endfunction()
