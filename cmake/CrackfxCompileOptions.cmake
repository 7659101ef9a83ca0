# Compile options for crackfx's own targets. Nothing here is global: targets opt in with
# crackfx_target_options(<target>).
#
# Determinism: no fast-math, and no contraction of a*b+c into FMA, so that a frame is the same
# bits whatever the optimiser decides (a frame is a pure function of its inputs, parameters and
# time: README, "Rendering on a farm").

add_library(crackfx_options INTERFACE)
add_library(crackfx::options ALIAS crackfx_options)
target_compile_options(crackfx_options INTERFACE
  -ffp-contract=off -fno-fast-math
  -Wall -Wextra -Wpedantic -Wshadow=local -Wno-unused-parameter)
if(CRACKFX_WERROR)
  target_compile_options(crackfx_options INTERFACE -Werror)
endif()

if(CRACKFX_SANITIZE)
  target_compile_options(crackfx_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(crackfx_options INTERFACE -fsanitize=address,undefined)
endif()

function(crackfx_target_options target)
  target_link_libraries(${target} PRIVATE crackfx::options)
endfunction()
