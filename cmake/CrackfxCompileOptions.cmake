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
  -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local> -Wno-unused-parameter)
if(CRACKFX_WERROR)
  target_compile_options(crackfx_options INTERFACE -Werror)
endif()

# The fuzz build: clang's libFuzzer coverage on every target of ours, with ASan and UBSan.
if(CRACKFX_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CRACKFX_BUILD_FUZZERS needs clang (libFuzzer): configure a separate "
      "folder with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang, or run tests/fuzz/run.sh")
  endif()
  set(CRACKFX_SANITIZE ON)
  target_compile_options(crackfx_options INTERFACE -fsanitize=fuzzer-no-link)
endif()

# vptr is left out: CGAL's arrangements reach their faces through iterators that downcast the
# DCEL's face to the arrangement's Face (a subclass adding no members), which the check reports
# inside CGAL's headers on every cell diagram.
if(CRACKFX_SANITIZE)
  target_compile_options(crackfx_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(crackfx_options INTERFACE -fsanitize=address,undefined)
endif()

function(crackfx_target_options target)
  target_link_libraries(${target} PRIVATE crackfx::options)
endfunction()
