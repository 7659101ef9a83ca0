# Unit tests of the demo (demo/): the scenes and their drawing, the pictures, the reusable inputs.
# A scene's digest printed by another process: the same bits as in the test's own.
add_executable(demo_scene_digest scene_digest.cpp)
target_link_libraries(demo_scene_digest PRIVATE crackfx::demo_scenes)
crackfx_target_options(demo_scene_digest)

add_executable(test_demo_scenes test_demo_scenes.cpp test_draw2d.cpp)
target_link_libraries(test_demo_scenes PRIVATE crackfx::demo_scenes GTest::gtest_main)
target_compile_definitions(test_demo_scenes PRIVATE
  CRACKFX_SCENE_DIGEST="$<TARGET_FILE:demo_scene_digest>")
add_dependencies(test_demo_scenes demo_scene_digest)
crackfx_target_options(test_demo_scenes)
gtest_discover_tests(test_demo_scenes DISCOVERY_TIMEOUT 60)

add_executable(test_demo_pictures test_pictures.cpp test_demo_inputs.cpp)
target_link_libraries(test_demo_pictures PRIVATE crackfx::demo GTest::gtest_main)
crackfx_target_options(test_demo_pictures)
gtest_discover_tests(test_demo_pictures DISCOVERY_TIMEOUT 60)

set_property(DIRECTORY PROPERTY LABELS unit demo)
