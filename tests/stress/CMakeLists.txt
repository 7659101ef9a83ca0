# Load and fault tests of the host with the real bundle: faults (SIGTERM, a full disk) on the
# crackfx executable. Label "stress".
add_executable(test_faults test_faults.cpp ${PROJECT_SOURCE_DIR}/tests/integration/cli_runner.cpp)
target_include_directories(test_faults PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration)
target_link_libraries(test_faults PRIVATE crackfx::host GTest::gtest_main OpenImageIO::OpenImageIO
  OpenEXR::OpenEXR)
target_compile_definitions(test_faults PRIVATE
  CRACKFX_EXE="$<TARGET_FILE:crackfx>"
  CRACKFX_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/testplugins"
  CRACKFX_BUNDLE_DIR="${CRACKFX_PLUGIN_DIR}")
add_dependencies(test_faults crackfx GainInvert CrackFX)
crackfx_target_options(test_faults)
gtest_discover_tests(test_faults PROPERTIES LABELS "stress" DISCOVERY_TIMEOUT 60)

# The load test: the bundle in process through crackfx::host (CRACKFX_SOAK=N for a longer soak).
add_executable(test_load test_load.cpp)
target_link_libraries(test_load PRIVATE crackfx::host GTest::gtest_main)
target_compile_definitions(test_load PRIVATE CRACKFX_BUNDLE_DIR="${CRACKFX_PLUGIN_DIR}")
add_dependencies(test_load CrackFX)
crackfx_target_options(test_load)
gtest_discover_tests(test_load PROPERTIES LABELS "stress" TIMEOUT 300 DISCOVERY_TIMEOUT 60)
