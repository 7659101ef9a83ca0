# Fuzz targets: one per reader of outside data (tests/fuzz/README.md). Each is built two ways:
#  - in an ordinary build (CRACKFX_BUILD_TESTS), with replay_main.cpp: ctest replays the
#    target's corpus (corpus/NAME/: the seeds and every crash input found), label "fuzz";
#  - with CRACKFX_BUILD_FUZZERS (clang), as a libFuzzer program with ASan and UBSan in
#    build-fuzz/fuzz/NAME, which run.sh runs for as long as asked.
set(CRACKFX_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
add_custom_target(fuzzers)

# crackfx_add_fuzzer(NAME SOURCES... LIBS...): fuzz_NAME.cpp is the target's source.
function(crackfx_add_fuzzer name)
  cmake_parse_arguments(FUZZ "" "" "SOURCES;LIBS" ${ARGN})
  set(target fuzz_${name})
  if(CRACKFX_BUILD_FUZZERS)
    add_executable(${target} ${target}.cpp ${FUZZ_SOURCES})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  else()
    add_executable(${target} ${target}.cpp ${FUZZ_SOURCES} replay_main.cpp)
  endif()
  target_link_libraries(${target} PRIVATE ${FUZZ_LIBS})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  crackfx_target_options(${target})
  add_dependencies(fuzzers ${target})
  if(CRACKFX_BUILD_TESTS AND NOT CRACKFX_BUILD_FUZZERS)
    add_test(NAME fuzz.${name}.corpus COMMAND ${target} ${CRACKFX_FUZZ_CORPUS}/${name})
    set_tests_properties(fuzz.${name}.corpus PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
endfunction()

crackfx_add_fuzzer(frame_list LIBS crackfx::host)
crackfx_add_fuzzer(output_pattern LIBS crackfx::host)
crackfx_add_fuzzer(param_text LIBS crackfx::host)
crackfx_add_fuzzer(image_read LIBS crackfx::host)
crackfx_add_fuzzer(sim_cache LIBS crackfx::core)
target_include_directories(fuzz_sim_cache PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
crackfx_add_fuzzer(params_json LIBS crackfx::host)
crackfx_add_fuzzer(ofx_image LIBS crackfx::plugin_glue)
# The plug-in's entry points (entry.cpp, as the bundle exports them) under a host whose suites
# answer from the input.
crackfx_add_fuzzer(ofx_suites SOURCES ofx_fuzz_host.cpp ${PROJECT_SOURCE_DIR}/plugin/src/entry.cpp
  LIBS crackfx::plugin_glue)
