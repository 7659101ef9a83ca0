# The OpenFX C API: the ABI that the plugin and the host share, owned by neither. Header only.
add_library(crackfx_openfx INTERFACE)
add_library(crackfx::openfx ALIAS crackfx_openfx)
target_include_directories(crackfx_openfx INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
