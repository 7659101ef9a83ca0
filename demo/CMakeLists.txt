# The built-in demo, `crackfx demo`: cartoon scenes drawn by our own code, rendered through the
# OFX plug-in with the host's C++ API (crackfx::host), as a user of that library would. No core
# type, no core header: of the effect only the plug-in's parameters and clips by name.

# The scenes: plates and mattes. Plain C++17: no OFX, no crackfx::core, no third-party library.
add_library(crackfx_demo_scenes STATIC
  src/demo_scenes.cpp src/draw2d.cpp src/scene_bowl.cpp src/scene_house.cpp src/scene_statue.cpp)
add_library(crackfx::demo_scenes ALIAS crackfx_demo_scenes)
target_include_directories(crackfx_demo_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
crackfx_target_options(crackfx_demo_scenes)

# The command (demoCommand): the scenes through the plug-in, their inputs as files, pictures
# and GIFs. The crackfx program (app/) links it.
add_library(crackfx_demo STATIC
  src/demo_command.cpp src/demo_render.cpp src/demo_inputs.cpp src/pictures.cpp
  src/picture_files.cpp)
add_library(crackfx::demo ALIAS crackfx_demo)
target_link_libraries(crackfx_demo PUBLIC crackfx::demo_scenes crackfx::host)
crackfx_target_options(crackfx_demo)

# Art-direction tool, not built by default: writes each scene's plate and mattes as PNGs
# (cmake --build <dir> --target crackfx_demo_preview; crackfx_demo_preview OUTDIR [W H]).
add_executable(crackfx_demo_preview EXCLUDE_FROM_ALL tools/demo_preview.cpp)
target_link_libraries(crackfx_demo_preview PRIVATE crackfx::demo)
crackfx_target_options(crackfx_demo_preview)

if(CRACKFX_BUILD_BENCHMARKS)
  add_executable(bench_demo_scenes bench/bench_demo_scenes.cpp)
  target_link_libraries(bench_demo_scenes PRIVATE crackfx::demo_scenes benchmark::benchmark_main)
  crackfx_target_options(bench_demo_scenes)
  set_target_properties(bench_demo_scenes PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CRACKFX_BIN_DIR})
endif()
