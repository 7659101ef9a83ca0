# The crackfx program: main.cpp puts the host's commands (render, describe) and the demo's
# side by side; large_pages.cpp is the process's operator new (huge pages for whole images).
add_executable(crackfx main.cpp large_pages.cpp)
target_link_libraries(crackfx PRIVATE crackfx::host crackfx::demo)
set_target_properties(crackfx PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CRACKFX_BIN_DIR})
crackfx_target_options(crackfx)

include(GNUInstallDirs)
install(TARGETS crackfx RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
