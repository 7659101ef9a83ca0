# Test art of our own (README.md): cartoon plates drawn in code with their mattes and clean
# backgrounds (crackfx_art), and the measures of what the effect does with them
# (crackfx_art_measure, measure.sh). The tests (label art) check the drawing and the measures.
set_property(DIRECTORY PROPERTY LABELS art)

add_library(crackfx_art_lib STATIC
  shapes.cpp drawing.cpp plates.cpp plate_files.cpp plane_exr.cpp measures.cpp)
target_include_directories(crackfx_art_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crackfx_art_lib PUBLIC Threads::Threads PRIVATE OpenEXR::OpenEXR Imath::Imath)
crackfx_target_options(crackfx_art_lib)

add_executable(crackfx_art crackfx_art.cpp)
target_link_libraries(crackfx_art PRIVATE crackfx_art_lib)
set_target_properties(crackfx_art PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CRACKFX_BIN_DIR})
crackfx_target_options(crackfx_art)

add_executable(crackfx_art_measure crackfx_art_measure.cpp)
target_link_libraries(crackfx_art_measure PRIVATE crackfx_art_lib)
set_target_properties(crackfx_art_measure PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CRACKFX_BIN_DIR})
crackfx_target_options(crackfx_art_measure)

add_executable(test_art test_measures.cpp test_plates.cpp)
target_link_libraries(test_art PRIVATE crackfx_art_lib GTest::gtest_main)
crackfx_target_options(test_art)
gtest_discover_tests(test_art PROPERTIES LABELS art DISCOVERY_TIMEOUT 60)

# The tools' files and messages; measure.sh end to end on one small plate (a few seconds).
add_test(NAME art.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${CRACKFX_BIN_DIR}
                              ${CMAKE_CURRENT_BINARY_DIR}/cli)
add_test(NAME art.measure_script COMMAND ${CMAKE_COMMAND} -E env PLATES=ball "HEIGHTS=40 80"
                                         SWEEP=8 REST=12 COMPARE=4,12
         bash ${CMAKE_CURRENT_SOURCE_DIR}/measure.sh ${CMAKE_BINARY_DIR}
              ${CMAKE_CURRENT_BINARY_DIR}/measure)
set_tests_properties(art.measure_script PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| ball \\| 40 \\| 1 \\| [0-9]+ \\| [0-9]+ \\|.*\\| ball \\| 80 \\|.*same/matched.*\\| ball \\| [0-9.]+ \\|")
