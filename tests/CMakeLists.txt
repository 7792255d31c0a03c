# Tests mirror src/: one folder per module, each with its own CMakeLists.txt.
foreach(m IN LISTS TTLSIM_MODULES ITEMS app integration)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt")
    add_subdirectory(${m})
  endif()
endforeach()
