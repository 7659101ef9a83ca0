# The OFX plugin bundle CrackFX.ofx.bundle: thin glue between the OpenFX C API and crackfx::core.
#
#   ${CRACKFX_PLUGIN_DIR}/CrackFX.ofx.bundle/Contents/Info.plist
#                                                /Linux-x86-64/CrackFX.ofx
#                                                /Resources/org.crackfx.CartoonCrackShatter.svg

set(CRACKFX_BUNDLE_NAME CrackFX)
set(CRACKFX_PLUGIN_ID org.crackfx.CartoonCrackShatter)
set(CRACKFX_PLUGIN_VERSION 1.0)
set(CRACKFX_BUNDLE_BINARY ${CRACKFX_BUNDLE_NAME}.ofx)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(CRACKFX_BUNDLE_ARCH Linux-x86-64)
else()
  set(CRACKFX_BUNDLE_ARCH Linux-${CMAKE_SYSTEM_PROCESSOR})
endif()
set(CRACKFX_BUNDLE_DIR ${CRACKFX_PLUGIN_DIR}/${CRACKFX_BUNDLE_NAME}.ofx.bundle)
# Exposed for tests/bundle.
set(CRACKFX_BUNDLE_DIR ${CRACKFX_BUNDLE_DIR} PARENT_SCOPE)
set(CRACKFX_BUNDLE_ARCH ${CRACKFX_BUNDLE_ARCH} PARENT_SCOPE)
set(CRACKFX_PLUGIN_ID ${CRACKFX_PLUGIN_ID} PARENT_SCOPE)

# Everything but the exported entry points, as a static library the unit tests link too.
add_library(crackfx_plugin_glue STATIC
  src/actions.cpp
  src/bake.cpp
  src/clips.cpp
  src/describe.cpp
  src/environment.cpp
  src/image_copy.cpp
  src/instance.cpp
  src/messages.cpp
  src/output_cache.cpp
  src/param_table.cpp
  src/params_ofx.cpp
  src/properties.cpp
  src/render.cpp
  src/sim_store.cpp
  src/suites.cpp)
add_library(crackfx::plugin_glue ALIAS crackfx_plugin_glue)
target_include_directories(crackfx_plugin_glue PUBLIC src)
target_link_libraries(crackfx_plugin_glue PUBLIC crackfx::core crackfx::openfx PRIVATE TBB::tbb)
set_target_properties(crackfx_plugin_glue PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON)
crackfx_target_options(crackfx_plugin_glue)

add_library(CrackFX MODULE src/entry.cpp)
target_link_libraries(CrackFX PRIVATE crackfx_plugin_glue crackfx::core crackfx::openfx)
set(CRACKFX_EXPORTS_MAP ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
# -z nodelete: a host's dlclose leaves the plug-in, and with it TBB, mapped. TBB starts its
# worker threads in the background and keeps them; unmapped under them (a host that unloads
# the plug-in just after a render that failed at once), they crash the host.
target_link_options(CrackFX PRIVATE
  -Wl,--version-script=${CRACKFX_EXPORTS_MAP}
  -Wl,--no-undefined  # every symbol resolved at link time, so dlopen cannot fail on one
  -Wl,-z,nodelete)
set_target_properties(CrackFX PROPERTIES
  PREFIX ""
  SUFFIX ".ofx"
  OUTPUT_NAME ${CRACKFX_BUNDLE_NAME}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CRACKFX_EXPORTS_MAP}
  LIBRARY_OUTPUT_DIRECTORY ${CRACKFX_BUNDLE_DIR}/Contents/${CRACKFX_BUNDLE_ARCH})
crackfx_target_options(CrackFX)

# Bundle metadata and icon, next to the binary.
configure_file(resources/Info.plist.in ${CRACKFX_BUNDLE_DIR}/Contents/Info.plist @ONLY)
configure_file(resources/${CRACKFX_PLUGIN_ID}.svg
  ${CRACKFX_BUNDLE_DIR}/Contents/Resources/${CRACKFX_PLUGIN_ID}.svg COPYONLY)

# cmake --install: the whole bundle into the OFX plugin folder.
set(CRACKFX_BUNDLE_INSTALL ${CRACKFX_OFX_INSTALL_DIR}/${CRACKFX_BUNDLE_NAME}.ofx.bundle)
# Component "bundle": `cmake --install <build> --component bundle` installs only the plugin.
install(TARGETS CrackFX
  LIBRARY DESTINATION ${CRACKFX_BUNDLE_INSTALL}/Contents/${CRACKFX_BUNDLE_ARCH} COMPONENT bundle)
install(FILES ${CRACKFX_BUNDLE_DIR}/Contents/Info.plist
  DESTINATION ${CRACKFX_BUNDLE_INSTALL}/Contents COMPONENT bundle)
install(FILES resources/${CRACKFX_PLUGIN_ID}.svg
  DESTINATION ${CRACKFX_BUNDLE_INSTALL}/Contents/Resources COMPONENT bundle)

# The README's parameter guide, written from the parameter table (tests/bundle checks that the
# README holds the current one): `cmake --build <build> --target update_param_guide`.
add_executable(crackfx_param_guide tools/param_guide.cpp)
target_link_libraries(crackfx_param_guide PRIVATE crackfx_plugin_glue)
crackfx_target_options(crackfx_param_guide)
add_custom_target(update_param_guide
  COMMAND crackfx_param_guide --update ${PROJECT_SOURCE_DIR}/README.md
  COMMENT "Writing the parameter guide into README.md")
