# Unit tests of crackfx::host (the OFX runtime, image I/O, command pieces): one executable per
# name below, from NAME.cpp. test_session_api also loads the GainInvert test plug-in in process.
set(CRACKFX_HOST_TESTS
  test_exr_scanline_read test_frame_range test_frame_writer test_image_io test_image_limits
  test_pass_files test_pipeline_files
  test_param_animation test_temp_files
  test_param_text test_pixels test_property_set test_session_api test_suites)
foreach(test_name ${CRACKFX_HOST_TESTS})
  add_executable(${test_name} ${test_name}.cpp)
  target_link_libraries(${test_name} PRIVATE crackfx::host GTest::gtest_main GTest::gmock
    OpenImageIO::OpenImageIO)
  target_compile_definitions(${test_name} PRIVATE
    CRACKFX_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/testplugins")
  crackfx_target_options(${test_name})
  # One label: discovered tests drop all but the first of a list; ctest -L takes a regular
  # expression, so "unit-host" is selected by -L unit and by -L host.
  gtest_discover_tests(${test_name} PROPERTIES LABELS "unit-host" DISCOVERY_TIMEOUT 60)
endforeach()
foreach(test_name test_pass_files test_exr_scanline_read test_pipeline_files)
  if(TARGET ${test_name})
    target_link_libraries(${test_name} PRIVATE OpenEXR::OpenEXR Imath::Imath)
  endif()
endforeach()
if(TARGET test_session_api)
  add_dependencies(test_session_api GainInvert Checkerboard)
endif()
