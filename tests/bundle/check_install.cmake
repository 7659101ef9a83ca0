# ctest script: `cmake --install --component bundle` puts a complete bundle under the install
# folder. Installs into a scratch DESTDIR, then checks it with check_layout.cmake.
# Usage: cmake -DBUILD_DIR=<build> -DSCRATCH=<dir> -DINSTALL_DIR=<CRACKFX_OFX_INSTALL_DIR>
#              -DARCH=... -DPLUGIN_ID=... -P check_install.cmake
file(REMOVE_RECURSE ${SCRATCH})
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env DESTDIR=${SCRATCH}
          ${CMAKE_COMMAND} --install ${BUILD_DIR} --component bundle
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}\n${err}")
endif()
set(BUNDLE ${SCRATCH}${INSTALL_DIR}/CrackFX.ofx.bundle)
include(${CMAKE_CURRENT_LIST_DIR}/check_layout.cmake)
file(REMOVE_RECURSE ${SCRATCH})
