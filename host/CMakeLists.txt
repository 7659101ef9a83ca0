# The crackfx CLI: a general OpenFX host (src/ofx/), image I/O (src/io/), the commands
# (src/cli/, src/job/) and main.cpp. crackfx::host is the library the executable and the tests
# link; OpenColorIO and OpenEXR stay PRIVATE so their headers never reach its users. OpenImageIO
# is only in the module crackfx_oiio.so (src/oiio/), loaded when a file needs it: linked, its
# ~250 shared libraries cost more start-up time than an EXR render takes.

file(GLOB CRACKFX_HOST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ofx/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/job/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
list(REMOVE_ITEM CRACKFX_HOST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/demo_unavailable.cpp)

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
  PUBLIC crackfx::openfx crackfx::core Threads::Threads
  PRIVATE OpenColorIO::OpenColorIO OpenEXR::OpenEXR OpenEXR::OpenEXRCore Imath::Imath
    ${CMAKE_DL_LIBS})
target_compile_definitions(crackfx_host_lib PRIVATE
  CRACKFX_VERSION="${PROJECT_VERSION}"
  CRACKFX_VERSION_MAJOR=${PROJECT_VERSION_MAJOR}
  CRACKFX_VERSION_MINOR=${PROJECT_VERSION_MINOR}
  CRACKFX_VERSION_PATCH=${PROJECT_VERSION_PATCH})
crackfx_target_options(crackfx_host_lib)

include(GNUInstallDirs)
add_library(crackfx_oiio MODULE src/oiio/oiio_module.cpp)
target_include_directories(crackfx_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
  $<TARGET_PROPERTY:crackfx::core,INTERFACE_INCLUDE_DIRECTORIES>)  # memory_limit.h, no code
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

# `crackfx demo` (src/demo/, its own CMakeLists.txt) provides runDemoCommand() in a target
# crackfx::demo, or at least in src/demo/demo_command.cpp; until then a stand-in says so.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/demo/CMakeLists.txt)
  add_subdirectory(src/demo)
endif()
add_executable(crackfx src/main.cpp src/large_pages.cpp)
target_link_libraries(crackfx PRIVATE crackfx::host)
if(TARGET crackfx::demo)
  target_link_libraries(crackfx PRIVATE crackfx::demo)
elseif(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/demo/demo_command.cpp)
  target_sources(crackfx PRIVATE src/demo/demo_command.cpp)
  if(TARGET crackfx::demo_scenes)
    target_link_libraries(crackfx PRIVATE crackfx::demo_scenes)
  endif()
else()
  target_sources(crackfx PRIVATE src/cli/demo_unavailable.cpp)
endif()
set_target_properties(crackfx PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CRACKFX_BIN_DIR})
crackfx_target_options(crackfx)

install(TARGETS crackfx RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CRACKFX_OCIO_CONFIG} DESTINATION ${CMAKE_INSTALL_DATADIR}/crackfx/ocio)
