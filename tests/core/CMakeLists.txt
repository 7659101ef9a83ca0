# Unit tests of crackfx::core: one executable per test file, so each stage builds and runs on its
# own (cmake --build build --target test_cells).
set(CRACKFX_CORE_TESTS
  test_build_cache
  test_camera
  test_camera_model
  test_cells
  test_contours
  test_crack_draw
  test_crack_timing
  test_effect
  test_effect_fracture
  test_effect_outputs
  test_effect_shadows
  test_fragments
  test_image
  test_inverted_matte
  test_see_through
  test_small_pieces
  test_keys
  test_layers
  test_matte_gap
  test_outline_band
  test_painted_shadow
  test_pinholes
  test_release
  test_render
  test_render_builders
  test_render_determinism
  test_render_isa
  test_render_outputs
  test_render_shadows
  test_row_fill
  test_texture_fill
  test_sim_cache
  test_sim_shapes
  test_sim_threads
  test_simulation
  test_sites
  test_swapped_halves
  test_views)
foreach(test_name ${CRACKFX_CORE_TESTS})
  add_executable(${test_name} ${test_name}.cpp)
  target_link_libraries(${test_name} PRIVATE crackfx::core GTest::gtest_main GTest::gmock)
  target_include_directories(${test_name} PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
  crackfx_target_options(${test_name})
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60)
endforeach()

# The other process of test_sim_threads: the same run on the threads it is given.
add_executable(sim_threads_child sim_threads_child.cpp)
target_link_libraries(sim_threads_child PRIVATE crackfx::core)
target_include_directories(sim_threads_child PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
crackfx_target_options(sim_threads_child)
target_compile_definitions(test_sim_threads PRIVATE
  CRACKFX_SIM_THREADS_CHILD="$<TARGET_FILE:sim_threads_child>")
add_dependencies(test_sim_threads sim_threads_child)

# Every .cpp of the code folders is named in a build list (they are listed, never globbed).
add_test(NAME SourcesAreListed COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_sources_listed.sh
                                       ${PROJECT_SOURCE_DIR})

# Labels for every test of this folder (gtest_discover_tests PROPERTIES would split a list).
set_property(DIRECTORY PROPERTY LABELS unit core)

# The cell layouts of drawings at several sizes as the effect lays them out (site_layouts), the
# measure of how much of them two resolutions of one drawing share (the demo house, the plates
# of tests/art): sites_agreement [--why] [HEIGHT...] [DRAWING...], a tool for the figures; and
# the test that the same art at 512 and 1024 lines and in proxies gets the same cells.
add_library(crackfx_site_layouts STATIC site_layouts.cpp)
target_link_libraries(crackfx_site_layouts PUBLIC crackfx::core crackfx_art_lib Imath::Imath)
target_include_directories(crackfx_site_layouts PUBLIC ${PROJECT_SOURCE_DIR}/core/src
                                                       ${CMAKE_CURRENT_SOURCE_DIR})
crackfx_target_options(crackfx_site_layouts)
add_executable(sites_agreement sites_agreement.cpp)
target_link_libraries(sites_agreement PRIVATE crackfx_site_layouts crackfx::demo_scenes)
crackfx_target_options(sites_agreement)
add_executable(test_sites_agreement test_sites_agreement.cpp)
target_link_libraries(test_sites_agreement PRIVATE crackfx_site_layouts GTest::gtest_main)
crackfx_target_options(test_sites_agreement)
gtest_discover_tests(test_sites_agreement DISCOVERY_TIMEOUT 60)
# The effect's proxy test makes its proxies with the host's box filter.
target_link_libraries(test_effect PRIVATE crackfx_site_layouts)
# Horizon From Plate, on drawings of its own and on the plates of tests/art.
add_executable(test_horizon test_horizon.cpp)
target_link_libraries(test_horizon PRIVATE crackfx_site_layouts GTest::gtest_main)
crackfx_target_options(test_horizon)
gtest_discover_tests(test_horizon DISCOVERY_TIMEOUT 60)
