# Benchmarks (Google Benchmark): one program per benchmark file. Speed is measured here, never in
# unit tests; compare ratios within one run, the machine is noisy.
foreach(bench_name bench_crack_model bench_effect bench_exr bench_render bench_simulation)
  add_executable(${bench_name} ${bench_name}.cpp)
  target_link_libraries(${bench_name} PRIVATE crackfx::core benchmark::benchmark_main)
  target_include_directories(${bench_name} PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
  crackfx_target_options(${bench_name})
  set_target_properties(${bench_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CRACKFX_BIN_DIR})
endforeach()
# bench_exr times the host's EXR writer (crackfx::host, OpenEXR) on a frame file.
if(TARGET bench_exr)
  target_link_libraries(bench_exr PRIVATE crackfx::host OpenEXR::OpenEXR Imath::Imath)
  target_include_directories(bench_exr PRIVATE ${PROJECT_SOURCE_DIR}/host/src)
endif()
# The simulation cache's files are the plug-in's (its SimulationStore).
target_link_libraries(bench_simulation PRIVATE crackfx::plugin_glue)
