# Test suites, one folder each. ctest runs them all; labels select groups (ctest -L unit).
include(GoogleTest)

foreach(suite core host testplugins bundle integration demo render art fuzz stress farm)
  add_subdirectory(${suite})
endforeach()
