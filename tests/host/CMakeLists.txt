# Unit tests of crackfx::host (the OFX runtime, image I/O, command pieces): one executable per
# test_*.cpp. test_session_api also loads the GainInvert test plug-in in process.
file(GLOB CRACKFX_HOST_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(test_source ${CRACKFX_HOST_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE crackfx::host GTest::gtest_main GTest::gmock
    OpenImageIO::OpenImageIO)
  target_compile_definitions(${test_name} PRIVATE
    CRACKFX_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/testplugins")
  crackfx_target_options(${test_name})
  # One label: discovered tests drop all but the first of a list; ctest -L takes a regular
  # expression, so "unit-host" is selected by -L unit and by -L host.
  gtest_discover_tests(${test_name} PROPERTIES LABELS "unit-host" DISCOVERY_TIMEOUT 60)
endforeach()
if(TARGET test_layer_files)
  target_link_libraries(test_layer_files PRIVATE OpenEXR::OpenEXR Imath::Imath)
endif()
if(TARGET test_session_api)
  add_dependencies(test_session_api GainInvert Checkerboard)
endif()
