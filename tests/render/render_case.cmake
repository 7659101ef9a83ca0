# One step of a reference-image case (cmake -P). Variables:
#   CRACKFX   the crackfx executable          CASE_DIR  tests/render/<case> (case.cmake, ref/)
#   IDIFF     OpenImageIO's idiff             WORK      a scratch folder of this case
#   MODE      render      the case's frames, in order, into WORK/forward (the fixture)
#             reference   each frame of WORK/forward against ref/ under the case's thresholds
#             reverse     the frames in reverse order, one thread, another process: the same bytes
#             tiles       the frames as 4 strips each: the same bytes
#             nudged      one frame with a parameter nudged must FAIL the reference comparison
#             inputs      inputs/render.sh (`crackfx render` on the files the demo wrote, by
#                         the crackfx that wrote them): the same bytes as the demo's frames
#             pictures    the demo's contact sheet, GIF and inputs exist and are readable
#             regenerate  renders the frames again and replaces ref/ (after an intended change)
cmake_minimum_required(VERSION 3.20)
include(${CASE_DIR}/case.cmake)
set(scene ${CASE_SCENE})

function(frame_name out frame)
  string(LENGTH "${frame}" n)
  set(padded "${frame}")
  while(n LESS 4)
    string(PREPEND padded "0")
    math(EXPR n "${n} + 1")
  endwhile()
  set(${out} "${scene}.${padded}.exr" PARENT_SCOPE)
endfunction()

# Runs `crackfx demo <scene> <case args> --frames LIST --out DIR --quiet EXTRA...`; fails the
# test on a non-zero exit.
function(run_demo dir frames)
  list(JOIN frames "," list)
  set(command ${CRACKFX} demo ${scene} ${CASE_ARGS} --frames ${list} --out ${dir} --quiet ${ARGN})
  list(JOIN command " " shown)
  message(STATUS "${shown}")
  file(REMOVE_RECURSE ${dir})
  execute_process(COMMAND ${command} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "crackfx demo exited with ${rc}: ${shown}")
  endif()
endfunction()

# idiff of one frame against its reference; `out` gets idiff's exit code (0 pass, 1 warn,
# 2 fail, 4 unreadable).
function(compare_with_reference out file frame_file)
  if(NOT IDIFF)
    message(FATAL_ERROR "idiff not found: install openimageio-tools (./setup.sh does)")
  endif()
  set(reference ${CASE_DIR}/ref/${frame_file})
  if(NOT EXISTS ${reference})
    message(FATAL_ERROR "no reference ${reference}: make them with the "
                        "regenerate_render_references target (tests/render/README.md)")
  endif()
  execute_process(COMMAND ${IDIFF} ${CASE_THRESHOLDS} ${file} ${reference}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE text)
  list(JOIN CASE_THRESHOLDS " " thresholds)
  message(STATUS "idiff ${thresholds} ${file} ${reference}: exit ${rc}\n${text}")
  set(${out} ${rc} PARENT_SCOPE)
endfunction()

# Every frame of `dir` byte for byte equal to WORK/forward's.
function(expect_same_bytes dir what)
  foreach(frame ${CASE_FRAMES})
    frame_name(f ${frame})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/forward/${scene}/frames/${f}
                            ${dir}/${f} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${what}: ${dir}/${f} differs from ${WORK}/forward/${scene}/frames/${f}")
    endif()
  endforeach()
  message(STATUS "${what}: ${CASE_FRAMES} byte for byte equal")
endfunction()

set(forward ${WORK}/forward)

if(MODE STREQUAL "render")
  run_demo(${forward} "${CASE_FRAMES}")

elseif(MODE STREQUAL "reference")
  set(failed "")
  foreach(frame ${CASE_FRAMES})
    frame_name(f ${frame})
    compare_with_reference(rc ${forward}/${scene}/frames/${f} ${f})
    if(rc GREATER 1)
      list(APPEND failed ${frame})
    endif()
  endforeach()
  if(failed)
    list(JOIN CASE_THRESHOLDS " " thresholds)
    message(FATAL_ERROR "frames ${failed} of ${scene} differ from tests/render/${scene}/ref/ "
                        "beyond ${thresholds}; if the change is intended, regenerate the "
                        "references (tests/render/README.md)")
  endif()

elseif(MODE STREQUAL "reverse")
  set(frames ${CASE_FRAMES})
  list(REVERSE frames)
  run_demo(${WORK}/reverse "${frames}" --threads 1)
  expect_same_bytes(${WORK}/reverse/${scene}/frames "reverse order, one thread, another process")

elseif(MODE STREQUAL "tiles")
  run_demo(${WORK}/tiles "${CASE_FRAMES}" --tiles 4)
  expect_same_bytes(${WORK}/tiles/${scene}/frames "four tiles")

elseif(MODE STREQUAL "nudged")
  list(GET CASE_NUDGE 0 name)
  list(GET CASE_NUDGE 1 value)
  # The nudge must really change the value the scene is tuned to.
  file(READ ${forward}/${scene}/inputs/params.json json)
  string(JSON tuned ERROR_VARIABLE missing GET "${json}" ${name})
  if(missing)
    message(FATAL_ERROR "the ${scene} scene sets no ${name}: nudge one it sets (case.cmake)")
  endif()
  if(tuned EQUAL value)
    message(FATAL_ERROR "${name}=${value} is the scene's own value: nudge it (case.cmake)")
  endif()
  run_demo(${WORK}/nudged ${CASE_NUDGE_FRAME} --set ${name}=${value})
  frame_name(f ${CASE_NUDGE_FRAME})
  compare_with_reference(rc ${WORK}/nudged/${scene}/frames/${f} ${f})
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "with ${name}=${value} (tuned: ${tuned}) frame ${CASE_NUDGE_FRAME} still "
                        "passes the reference comparison (idiff exit ${rc}, 2 expected): the "
                        "thresholds cannot see that change")
  endif()
  message(STATUS "${name} ${tuned} -> ${value}: the comparison fails, as it must")

elseif(MODE STREQUAL "inputs")
  # No CRACKFX and no crackfx on the PATH: the script runs the crackfx that wrote it.
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=CRACKFX PATH=/usr/bin:/bin
                          sh ${forward}/${scene}/inputs/render.sh
                          "${WORK}/rerender/${scene}.####.exr" --quiet
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "inputs/render.sh exited with ${rc}")
  endif()
  expect_same_bytes(${WORK}/rerender "crackfx render on the demo's input files")

elseif(MODE STREQUAL "pictures")
  set(dir ${forward}/${scene})
  foreach(file ${scene}_sheet.png ${scene}.gif inputs/plate.png inputs/plate.exr inputs/fh.png
               inputs/bh.exr inputs/shadow.png inputs/background.exr inputs/params.json)
    if(NOT EXISTS ${dir}/${file})
      message(FATAL_ERROR "crackfx demo did not write ${dir}/${file}")
    endif()
    file(SIZE ${dir}/${file} size)
    if(size EQUAL 0)
      message(FATAL_ERROR "${dir}/${file} is empty")
    endif()
  endforeach()
  # Readable images (idiff of a file with itself reads it whole).
  foreach(file ${scene}_sheet.png ${scene}.gif)
    execute_process(COMMAND ${IDIFF} ${dir}/${file} ${dir}/${file} RESULT_VARIABLE rc
                    OUTPUT_QUIET ERROR_QUIET)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${dir}/${file} cannot be read (idiff exit ${rc})")
    endif()
  endforeach()

elseif(MODE STREQUAL "regenerate")
  run_demo(${WORK}/regenerate "${CASE_FRAMES}")
  file(REMOVE_RECURSE ${CASE_DIR}/ref)
  foreach(frame ${CASE_FRAMES})
    frame_name(f ${frame})
    file(COPY ${WORK}/regenerate/${scene}/frames/${f} DESTINATION ${CASE_DIR}/ref)
  endforeach()
  message(STATUS "wrote ${CASE_DIR}/ref/: frames ${CASE_FRAMES}")

else()
  message(FATAL_ERROR "unknown MODE '${MODE}'")
endif()
