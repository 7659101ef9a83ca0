# Built-in demo scenes for `crackfx demo`: cartoon plates and mattes drawn by our own code.
# Plain C++17: no OFX, no crackfx::core, no third-party library.
add_library(crackfx_demo_scenes STATIC
  demo_scenes.cpp draw2d.cpp scene_bowl.cpp scene_house.cpp scene_statue.cpp)
add_library(crackfx::demo_scenes ALIAS crackfx_demo_scenes)
# Consumers include "demo/demo_scenes.h".
target_include_directories(crackfx_demo_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
crackfx_target_options(crackfx_demo_scenes)

# `crackfx demo` (runDemoCommand): the scenes through the OFX plugin, pictures, GIFs. The host's
# CMakeLists links crackfx::demo into the crackfx executable when this target exists.
add_library(crackfx_demo STATIC
  demo_command.cpp demo_render.cpp demo_inputs.cpp pictures.cpp picture_files.cpp)
add_library(crackfx::demo ALIAS crackfx_demo)
target_link_libraries(crackfx_demo PUBLIC crackfx::demo_scenes crackfx::host)
crackfx_target_options(crackfx_demo)

# Art-direction tool, not built by default: writes each scene's plate and mattes as PNGs
# (cmake --build <dir> --target crackfx_demo_preview; crackfx_demo_preview OUTDIR [W H]).
add_executable(crackfx_demo_preview EXCLUDE_FROM_ALL tools/demo_preview.cpp)
target_link_libraries(crackfx_demo_preview PRIVATE crackfx::demo)
crackfx_target_options(crackfx_demo_preview)

if(CRACKFX_BUILD_TESTS)
  add_executable(test_demo_scenes test_demo_scenes.cpp test_draw2d.cpp)
  target_link_libraries(test_demo_scenes PRIVATE crackfx::demo_scenes GTest::gtest_main)
  crackfx_target_options(test_demo_scenes)
  gtest_discover_tests(test_demo_scenes DISCOVERY_TIMEOUT 60)
  add_executable(test_demo_pictures test_pictures.cpp test_demo_inputs.cpp)
  target_link_libraries(test_demo_pictures PRIVATE crackfx::demo GTest::gtest_main)
  crackfx_target_options(test_demo_pictures)
  gtest_discover_tests(test_demo_pictures DISCOVERY_TIMEOUT 60)
  set_property(DIRECTORY PROPERTY LABELS unit demo)
endif()

if(CRACKFX_BUILD_BENCHMARKS)
  add_executable(bench_demo_scenes bench_demo_scenes.cpp)
  target_link_libraries(bench_demo_scenes PRIVATE crackfx::demo_scenes benchmark::benchmark_main)
  crackfx_target_options(bench_demo_scenes)
  set_target_properties(bench_demo_scenes PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CRACKFX_BIN_DIR})
endif()
