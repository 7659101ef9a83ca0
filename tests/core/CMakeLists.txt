# Unit tests of crackfx::core: one executable per test_*.cpp file, so each stage builds and runs
# on its own (cmake --build build --target test_cells).
file(GLOB CRACKFX_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(test_source ${CRACKFX_CORE_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE crackfx::core GTest::gtest_main GTest::gmock)
  target_include_directories(${test_name} PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
  crackfx_target_options(${test_name})
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60)
endforeach()

# Labels for every test of this folder (gtest_discover_tests PROPERTIES would split a list).
set_property(DIRECTORY PROPERTY LABELS unit core)
