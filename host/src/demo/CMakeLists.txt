# Built-in demo scenes for `crackfx demo`: cartoon plates and mattes drawn by our own code.
# Plain C++17: no OFX, no crackfx::core, no third-party library.
add_library(crackfx_demo_scenes STATIC
  demo_scenes.cpp draw2d.cpp scene_bowl.cpp scene_house.cpp scene_statue.cpp)
add_library(crackfx::demo_scenes ALIAS crackfx_demo_scenes)
# Consumers include "demo/demo_scenes.h".
target_include_directories(crackfx_demo_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
crackfx_target_options(crackfx_demo_scenes)

# Art-direction tool, not built by default: writes each scene's plate and mattes as PNGs
# (cmake --build <dir> --target crackfx_demo_preview; crackfx_demo_preview OUTDIR [W H]).
add_executable(crackfx_demo_preview EXCLUDE_FROM_ALL tools/demo_preview.cpp)
target_link_libraries(crackfx_demo_preview PRIVATE crackfx::demo_scenes OpenImageIO::OpenImageIO)
crackfx_target_options(crackfx_demo_preview)

if(CRACKFX_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_demo_scenes test_demo_scenes.cpp test_draw2d.cpp)
  target_link_libraries(test_demo_scenes PRIVATE crackfx::demo_scenes GTest::gtest_main)
  crackfx_target_options(test_demo_scenes)
  gtest_discover_tests(test_demo_scenes DISCOVERY_TIMEOUT 60)
  # Labels go on after discovery: CMake 3.25's gtest_discover_tests flattens a list-valued
  # PROPERTIES LABELS "unit;demo" into LABELS unit plus a stray property.
  set(_demo_labels ${CMAKE_CURRENT_BINARY_DIR}/test_demo_scenes_labels.cmake)
  file(WRITE ${_demo_labels}
    "if(test_demo_scenes_TESTS)\n"
    "  set_tests_properties(\${test_demo_scenes_TESTS} PROPERTIES LABELS \"unit;demo\")\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_demo_labels})
  # host/ is added before the top level calls enable_testing(), so this directory gets no test
  # file of its own: hand the discovered tests to the top level's.
  if(NOT CMAKE_TESTING_ENABLED)
    get_property(_demo_test_files DIRECTORY PROPERTY TEST_INCLUDE_FILES)
    set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY TEST_INCLUDE_FILES
      ${_demo_test_files})
  endif()
endif()

if(CRACKFX_BUILD_BENCHMARKS)
  add_executable(bench_demo_scenes bench_demo_scenes.cpp)
  target_link_libraries(bench_demo_scenes PRIVATE crackfx::demo_scenes benchmark::benchmark_main)
  crackfx_target_options(bench_demo_scenes)
  set_target_properties(bench_demo_scenes PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CRACKFX_BIN_DIR})
endif()
