# Render farms: render --resume, bake and the farm commands end to end on the built crackfx
# (test_farm_cli, label integration-farm), and a real one-node Slurm cluster started on loopback
# by each test script (label farm; needs root and Debian's Slurm and MUNGE packages, which
# ./setup.sh installs: without them the tests fail and say why).
add_executable(test_farm_cli test_resume.cpp test_bake_cli.cpp ../integration/cli_runner.cpp)
target_include_directories(test_farm_cli PRIVATE ../integration)
target_link_libraries(test_farm_cli PRIVATE crackfx::host GTest::gtest_main OpenImageIO::OpenImageIO
  nlohmann_json::nlohmann_json)
target_compile_definitions(test_farm_cli PRIVATE
  CRACKFX_EXE="$<TARGET_FILE:crackfx>"
  CRACKFX_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/testplugins"
  CRACKFX_BUNDLE_DIR="${CRACKFX_PLUGIN_DIR}")
add_dependencies(test_farm_cli crackfx GainInvert)
if(TARGET CrackFX)
  add_dependencies(test_farm_cli CrackFX)
endif()
crackfx_target_options(test_farm_cli)
# One label: discovered tests drop all but the first of a list (-L farm and -L integration both
# select "integration-farm").
gtest_discover_tests(test_farm_cli PROPERTIES LABELS "integration-farm" DISCOVERY_TIMEOUT 60)

# The Slurm tests: each starts its own cluster and tears it down by the PIDs it started (also
# when it fails or is interrupted). Run one at a time: they time a real scheduler.
foreach(name shot kill)
  add_test(NAME FarmSlurm.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_farm_${name}.sh
    $<TARGET_FILE:crackfx>)
  set_tests_properties(FarmSlurm.${name} PROPERTIES LABELS farm RUN_SERIAL ON TIMEOUT 150)
endforeach()
