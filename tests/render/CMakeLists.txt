# Reference-image tests of the built-in demo scenes (tests/render/README.md): each case renders
# a few key frames with `crackfx demo` at a small size, compares them with the EXRs in its ref/
# folder under explicit idiff thresholds, checks that the frames are the same bytes in another
# process, in reverse order and as tiles, and that a small parameter change fails the
# comparison.
set_property(DIRECTORY PROPERTY LABELS render)
find_program(CRACKFX_IDIFF idiff)

set(CRACKFX_RENDER_CASES bowl house statue)
set(CRACKFX_RENDER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/render_case.cmake)

function(crackfx_render_step case mode)
  set(name render.${case}.${mode})
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DCRACKFX=$<TARGET_FILE:crackfx> -DIDIFF=${CRACKFX_IDIFF}
            -DCASE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/${case}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${case} -DMODE=${mode}
            -P ${CRACKFX_RENDER_SCRIPT})
  if(mode STREQUAL "render")
    set_tests_properties(${name} PROPERTIES FIXTURES_SETUP render_${case})
  else()
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED render_${case})
  endif()
endfunction()

foreach(case ${CRACKFX_RENDER_CASES})
  foreach(mode render reference reverse tiles nudged pictures)
    crackfx_render_step(${case} ${mode})
  endforeach()
endforeach()
# `crackfx render` on the files the demo wrote: one scene is enough (the same code path).
crackfx_render_step(bowl inputs)

# After an intended change of the effect or the scenes: rewrites every case's ref/ folder
# (cmake --build build --target regenerate_render_references; see README.md).
set(regenerate_commands "")
foreach(case ${CRACKFX_RENDER_CASES})
  list(APPEND regenerate_commands
    COMMAND ${CMAKE_COMMAND} -DCRACKFX=$<TARGET_FILE:crackfx>
            -DCASE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/${case}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${case} -DMODE=regenerate
            -P ${CRACKFX_RENDER_SCRIPT})
endforeach()
add_custom_target(regenerate_render_references ${regenerate_commands}
  DEPENDS crackfx CrackFX
  COMMENT "Rendering the reference frames of tests/render/*/ref/"
  VERBATIM)
