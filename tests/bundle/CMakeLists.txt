# Tests of the OpenFX headers and of the CrackFX.ofx.bundle binary and glue (no host involved;
# host-driven tests are in tests/integration).

# Every test here carries the label "bundle" (a directory label: gtest_discover_tests cannot
# pass a list of labels); unit tests also carry "unit".
set_property(DIRECTORY PROPERTY LABELS bundle)

# The headers compile from C and from C++ and keep the layout of the specification.
add_executable(test_ofx_headers_c test_ofx_headers_c.c)
set_target_properties(test_ofx_headers_c PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
add_executable(test_ofx_headers_cpp test_ofx_headers_cpp.cpp)
foreach(t test_ofx_headers_c test_ofx_headers_cpp)
  target_link_libraries(${t} PRIVATE crackfx::openfx)
  crackfx_target_options(${t})
  add_test(NAME ${t} COMMAND ${t})
  set_tests_properties(${t} PROPERTIES LABELS unit)
endforeach()

# The plug-in's glue on its own: parameter table, image copies, the outputs cache (over core's
# test fixtures).
foreach(name test_param_table test_image_copy test_output_cache test_environment)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE crackfx::plugin_glue GTest::gtest_main)
  crackfx_target_options(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endforeach()
target_include_directories(test_output_cache PRIVATE ${PROJECT_SOURCE_DIR}/tests/core
                                                     ${PROJECT_SOURCE_DIR}/core/src)

# The simulation store's files, and processes sharing them: sim_store_child is the other process
# (a program of its own, so no test of it shows up as skipped).
add_executable(sim_store_child sim_store_child.cpp)
add_executable(test_sim_store test_sim_store.cpp)
# The bake of a shot into the Cache Folder's files.
add_executable(test_bake test_bake.cpp)
target_link_libraries(sim_store_child PRIVATE crackfx::plugin_glue)
target_link_libraries(test_sim_store PRIVATE crackfx::plugin_glue GTest::gtest_main)
target_link_libraries(test_bake PRIVATE crackfx::plugin_glue GTest::gtest_main)
foreach(name sim_store_child test_sim_store test_bake)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/core
                                             ${PROJECT_SOURCE_DIR}/core/src)
  crackfx_target_options(${name})
endforeach()
target_compile_definitions(test_sim_store PRIVATE
  CRACKFX_SIM_STORE_CHILD="$<TARGET_FILE:sim_store_child>")
add_dependencies(test_sim_store sim_store_child)
gtest_discover_tests(test_sim_store PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
gtest_discover_tests(test_bake PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The built bundle: dlopen and entry points, exported symbols, layout, install.
set(CRACKFX_OFX_BINARY ${CRACKFX_BUNDLE_DIR}/Contents/${CRACKFX_BUNDLE_ARCH}/CrackFX.ofx)
add_executable(test_bundle_load test_bundle_load.cpp)
target_link_libraries(test_bundle_load PRIVATE crackfx::openfx GTest::gtest_main ${CMAKE_DL_LIBS})
target_compile_definitions(test_bundle_load PRIVATE CRACKFX_OFX_PATH="${CRACKFX_OFX_BINARY}")
add_dependencies(test_bundle_load CrackFX)
crackfx_target_options(test_bundle_load)
gtest_discover_tests(test_bundle_load DISCOVERY_TIMEOUT 60)

# The plug-in's entry points under hosts that lay images out as real hosts do (bottom-up rows,
# odd bounds and regions, 8 and 16 bits, pixel aspect 2, tiles): the fuzz target's host.
# And under what hosts ask (odd windows, tiles of two frames on several threads at once, frames
# in any order, times, keys, edits, missing suites, depths, premultiplication, NaNs).
foreach(name test_host_behaviours test_host_requests test_host_sessions)
  add_executable(${name} ${name}.cpp
    ${PROJECT_SOURCE_DIR}/tests/fuzz/ofx_fuzz_host.cpp ${PROJECT_SOURCE_DIR}/plugin/src/entry.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
  target_link_libraries(${name} PRIVATE crackfx::plugin_glue GTest::gtest_main)
  crackfx_target_options(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endforeach()

find_program(CRACKFX_LDD ldd)
add_test(NAME bundle_exports
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOFX=${CRACKFX_OFX_BINARY}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)
add_test(NAME bundle_layout
  COMMAND ${CMAKE_COMMAND} -DBUNDLE=${CRACKFX_BUNDLE_DIR} -DARCH=${CRACKFX_BUNDLE_ARCH}
          -DPLUGIN_ID=${CRACKFX_PLUGIN_ID} -DLDD=${CRACKFX_LDD}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.cmake)
add_test(NAME bundle_install
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/install-scratch
          -DINSTALL_DIR=${CRACKFX_OFX_INSTALL_DIR} -DARCH=${CRACKFX_BUNDLE_ARCH}
          -DPLUGIN_ID=${CRACKFX_PLUGIN_ID} -DLDD=${CRACKFX_LDD}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)

# The README's parameter guide is the one the parameter table writes (every parameter, its
# default, range and hint); `cmake --build <build> --target update_param_guide` refreshes it.
add_test(NAME readme_param_guide
  COMMAND crackfx_param_guide --check ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(readme_param_guide PROPERTIES LABELS unit)
