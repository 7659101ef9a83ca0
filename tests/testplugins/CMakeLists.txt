# Two small OFX plug-ins on the raw C API, each in its own bundle under this build folder:
#   GainInvert.ofx.bundle   (Filter/General; tiles; multithread suite; identity; failAtFrame)
#   Checkerboard.ofx.bundle (Generator; Double2D, choice, RGB; default region of definition,
#                            pixel aspect ratio)
#   Passes.ofx.bundle       (Filter; an "output" choice of passes, for render --passes)
#   ApiVersions.ofx.bundle  (Grey, a Generator of API version 1, and a plug-in of API version 2
#                            that the host must skip)
# The integration tests run the crackfx CLI on them.
set(CRACKFX_TESTPLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR})

function(crackfx_add_test_plugin name source)
  add_library(${name} MODULE ${source})
  target_link_libraries(${name} PRIVATE crackfx::openfx m)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${name} PROPERTIES
    PREFIX "" SUFFIX ".ofx" C_STANDARD 99 C_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CRACKFX_TESTPLUGIN_DIR}/${name}.ofx.bundle/Contents/Linux-x86-64)
  crackfx_target_options(${name})
endfunction()

crackfx_add_test_plugin(GainInvert gain_invert.c)
crackfx_add_test_plugin(Checkerboard checkerboard.c)
crackfx_add_test_plugin(Passes passes.c)
crackfx_add_test_plugin(ApiVersions api_versions.c)
