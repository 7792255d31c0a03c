# Tests mirror src/ (one folder per module) plus cross-module folders (app, integration, …).
# Every sub-folder with a CMakeLists.txt is included.
file(GLOB children LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(child IN LISTS children)
  if(IS_DIRECTORY ${child} AND EXISTS ${child}/CMakeLists.txt)
    add_subdirectory(${child})
  endif()
endforeach()

# ttlsim_unit_tests builds what `ctest -L unit` runs and nothing more (the sanitizer pass of
# scripts/test.sh): the GoogleTest executables with unit-labelled tests, plus the ttlsim and
# psd_cli_tool executables that the unit-labelled command-line tests drive.
get_property(unit_targets GLOBAL PROPERTY TTLSIM_UNIT_TEST_TARGETS)
list(REMOVE_DUPLICATES unit_targets)
add_custom_target(ttlsim_unit_tests)
add_dependencies(ttlsim_unit_tests ${unit_targets} ttlsim psd_cli_tool)
