# crackfx::host: a general OpenFX host (src/ofx/), image I/O (src/io/), the C++ API of jobs
# (src/job/) and the render and describe commands (src/cli/). The crackfx program (app/), the
# demo (demo/) and the tests link it; of the effect it uses only crackfx::base (Status, Image,
# timings). OpenColorIO, OpenEXR and nlohmann::json stay PRIVATE so their headers never reach
# its users. OpenImageIO is only in the
# module crackfx_oiio.so (src/oiio/), loaded when a file needs it: linked, its ~250 shared
# libraries cost more start-up time than an EXR render takes.

set(CRACKFX_HOST_SOURCES
  src/ofx/animation.cpp src/ofx/clip.cpp src/ofx/debug.cpp src/ofx/effect.cpp src/ofx/host.cpp
  src/ofx/image_effect_suite.cpp src/ofx/instance.cpp src/ofx/instance_images.cpp
  src/ofx/instance_render.cpp src/ofx/memory_suite.cpp src/ofx/message_suite.cpp
  src/ofx/multithread_suite.cpp src/ofx/param.cpp src/ofx/param_suite.cpp src/ofx/plugin.cpp
  src/ofx/progress_suite.cpp src/ofx/property_set.cpp src/ofx/property_suite.cpp
  src/ofx/standard_props.cpp src/ofx/thread_pool.cpp
  src/io/colour.cpp src/io/executable_dir.cpp src/io/exr_layers.cpp src/io/exr_threads.cpp
  src/io/exr_write.cpp src/io/file_problem.cpp src/io/image_read.cpp src/io/oiio_loader.cpp
  src/io/temp_files.cpp
  src/io/exr_check.cpp src/io/exr_file_stream.cpp src/io/exr_header_check.cpp
  src/io/exr_repeat.cpp src/io/exr_scanline_read.cpp src/io/exr_zip_chunks.cpp
  src/io/half_convert.cpp src/io/cpus.cpp
  src/job/clip_files.cpp src/job/frame_range.cpp src/job/json.cpp src/job/passes.cpp
  src/job/output_pattern.cpp src/job/param_text.cpp src/job/params_file.cpp src/job/profile.cpp src/job/render_job.cpp
  src/job/session.cpp src/job/farm_plan.cpp src/job/frame_writer.cpp src/job/resume.cpp
  src/job/shot_key.cpp src/job/proxy.cpp
  src/cli/args.cpp src/cli/commands.cpp src/cli/console.cpp src/cli/describe_command.cpp
  src/cli/render_command.cpp src/cli/bake_command.cpp src/cli/farm_command.cpp
  src/cli/slurm_client.cpp src/cli/process_limits.cpp)

# The OCIO config ships beside the executable (bin/ocio/ in the build tree, share/crackfx/ocio/
# once installed; the program looks in both) and is also compiled in, so a copied binary still
# converts colour.
set(CRACKFX_OCIO_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/ocio/config.ocio)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CRACKFX_OCIO_CONFIG})
file(READ ${CRACKFX_OCIO_CONFIG} CRACKFX_OCIO_CONFIG_TEXT)
configure_file(src/io/ocio_builtin_config.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/io/ocio_builtin_config.h @ONLY)
configure_file(${CRACKFX_OCIO_CONFIG} ${CRACKFX_BIN_DIR}/ocio/config.ocio COPYONLY)

add_library(crackfx_host_lib STATIC ${CRACKFX_HOST_SOURCES})
add_library(crackfx::host ALIAS crackfx_host_lib)
target_include_directories(crackfx_host_lib
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(crackfx_host_lib
  PUBLIC crackfx::openfx crackfx::base Threads::Threads
  PRIVATE OpenColorIO::OpenColorIO OpenEXR::OpenEXR OpenEXR::OpenEXRCore Imath::Imath ZLIB::ZLIB
    nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(crackfx_host_lib PRIVATE
  CRACKFX_VERSION="${PROJECT_VERSION}"
  CRACKFX_VERSION_MAJOR=${PROJECT_VERSION_MAJOR}
  CRACKFX_VERSION_MINOR=${PROJECT_VERSION_MINOR}
  CRACKFX_VERSION_PATCH=${PROJECT_VERSION_PATCH})
crackfx_target_options(crackfx_host_lib)

include(GNUInstallDirs)
add_library(crackfx_oiio MODULE src/oiio/oiio_module.cpp)
target_include_directories(crackfx_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
  $<TARGET_PROPERTY:crackfx::base,INTERFACE_INCLUDE_DIRECTORIES>)  # memory_limit.h, no code
target_link_libraries(crackfx_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(crackfx_oiio PROPERTIES PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY ${CRACKFX_BIN_DIR} CXX_VISIBILITY_PRESET hidden)
crackfx_target_options(crackfx_oiio)
target_compile_definitions(crackfx_host_lib PRIVATE
  CRACKFX_OIIO_MODULE_INSTALL_DIR="${CMAKE_INSTALL_LIBDIR}/crackfx"
  CRACKFX_OIIO_MODULE_BUILD_PATH="${CRACKFX_BIN_DIR}/crackfx_oiio.so")
# Whatever links the host may read a non-EXR file: the module is built with it.
add_dependencies(crackfx_host_lib crackfx_oiio)
install(TARGETS crackfx_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/crackfx)

install(FILES ${CRACKFX_OCIO_CONFIG} DESTINATION ${CMAKE_INSTALL_DATADIR}/crackfx/ocio)
