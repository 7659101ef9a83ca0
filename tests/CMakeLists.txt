# Test suites, one folder each. ctest runs them all; labels select groups (ctest -L unit).
include(GoogleTest)

foreach(suite core host testplugins bundle integration render art)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
