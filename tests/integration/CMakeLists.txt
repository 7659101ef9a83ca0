# Integration tests: run the built crackfx executable on the test plug-ins and on
# CrackFX.ofx.bundle, and check its exit codes, messages and output EXRs (read with OIIO).
add_executable(test_cli test_cli.cpp cli_runner.cpp)
target_link_libraries(test_cli PRIVATE crackfx::host GTest::gtest_main OpenImageIO::OpenImageIO
  OpenEXR::OpenEXR nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE
  CRACKFX_EXE="$<TARGET_FILE:crackfx>"
  CRACKFX_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/testplugins"
  CRACKFX_BUNDLE_DIR="${CRACKFX_PLUGIN_DIR}")
add_dependencies(test_cli crackfx CrackFX GainInvert Checkerboard Passes ApiVersions)
crackfx_target_options(test_cli)
# One label: discovered tests drop all but the first of a list; ctest -L takes a regular
# expression, so "integration-host" is selected by -L integration and by -L host.
gtest_discover_tests(test_cli PROPERTIES LABELS "integration-host" DISCOVERY_TIMEOUT 60)

# Proxy renders (--render-scale) through the CLI and the bundle, against full renders downscaled
# by the host's own filter; the vase plate is drawn by crackfx_art.
add_executable(test_proxy test_proxy.cpp cli_runner.cpp)
target_link_libraries(test_proxy PRIVATE crackfx::host GTest::gtest_main OpenImageIO::OpenImageIO
  OpenEXR::OpenEXR)
target_compile_definitions(test_proxy PRIVATE
  CRACKFX_EXE="$<TARGET_FILE:crackfx>"
  CRACKFX_ART_EXE="$<TARGET_FILE:crackfx_art>"
  CRACKFX_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/testplugins"
  CRACKFX_BUNDLE_DIR="${CRACKFX_PLUGIN_DIR}")
add_dependencies(test_proxy crackfx CrackFX crackfx_art GainInvert Checkerboard)
crackfx_target_options(test_proxy)
gtest_discover_tests(test_proxy PROPERTIES LABELS "integration-host" DISCOVERY_TIMEOUT 60)

# User mistakes through the CLI: each said once, naming the thing and the fix.
add_executable(test_user_mistakes test_user_mistakes.cpp cli_runner.cpp)
target_link_libraries(test_user_mistakes PRIVATE crackfx::host GTest::gtest_main
  OpenImageIO::OpenImageIO OpenEXR::OpenEXR)
target_compile_definitions(test_user_mistakes PRIVATE
  CRACKFX_EXE="$<TARGET_FILE:crackfx>"
  CRACKFX_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/testplugins"
  CRACKFX_BUNDLE_DIR="${CRACKFX_PLUGIN_DIR}")
add_dependencies(test_user_mistakes crackfx CrackFX Checkerboard)
crackfx_target_options(test_user_mistakes)
gtest_discover_tests(test_user_mistakes PROPERTIES LABELS "integration-host" DISCOVERY_TIMEOUT 60)

# The user mistakes of tests/cli/user_mistakes.sh, as a shell session (about a minute).
add_test(NAME cli.user_mistakes
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/cli/user_mistakes.sh $<TARGET_FILE:crackfx>
             ${CMAKE_CURRENT_BINARY_DIR}/user_mistakes)
set_tests_properties(cli.user_mistakes PROPERTIES LABELS "integration-host" TIMEOUT 300)

# Every example of the commands' --help, run as printed (a few seconds).
add_test(NAME cli.help_examples
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/cli/help_examples.sh $<TARGET_FILE:crackfx>
             ${CMAKE_CURRENT_BINARY_DIR}/help_examples)
set_tests_properties(cli.help_examples PROPERTIES LABELS "integration-host" TIMEOUT 120)

# What a render farm does to a render (tests/cli/farm_faults.sh): CPU and memory limits, split
# ranges, kills (under a minute).
add_test(NAME cli.farm_faults
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/cli/farm_faults.sh $<TARGET_FILE:crackfx>
             ${CMAKE_CURRENT_BINARY_DIR}/farm_faults)
set_tests_properties(cli.farm_faults PROPERTIES LABELS "integration-host" TIMEOUT 300)

# The files and machines a pipeline brings (tests/cli/pipeline_files.sh): EXRs as Nuke and
# renderers write them, 16-bit, CMYK and multi-page files, ulimit -v and -d (about 20 s).
add_test(NAME cli.pipeline_files
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/cli/pipeline_files.sh $<TARGET_FILE:crackfx>
             ${CMAKE_CURRENT_BINARY_DIR}/pipeline_files)
set_tests_properties(cli.pipeline_files PROPERTIES LABELS "integration-host" TIMEOUT 300)

# Which part includes which: the host and the demo of the effect only crackfx::base.
add_test(NAME parts.includes
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_parts.cmake)
set_tests_properties(parts.includes PROPERTIES LABELS "integration-host")

# What ./setup.sh builds for each command (stand-ins for cmake and ctest): demo and build no
# tests or benchmarks.
add_test(NAME setup.commands
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_setup.sh ${PROJECT_SOURCE_DIR}
             ${CMAKE_CURRENT_BINARY_DIR}/setup_check)
set_tests_properties(setup.commands PROPERTIES LABELS "integration-host")
