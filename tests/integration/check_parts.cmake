# The parts as the design draws them, from the code's #include lines (cmake -P, SOURCE_DIR the
# repository): the host and the demo use of the effect only crackfx::base (crackfx/status.h,
# image.h, profile.h, memory_limit.h and the header-only rng.h and key.h, with the geometry.h
# types key.h hashes), and the host's library includes nothing of the demo. Fails naming each
# file and line that breaks it.
cmake_minimum_required(VERSION 3.20)
set(base_headers status.h image.h profile.h memory_limit.h rng.h key.h geometry.h)
set(problems "")

function(check_includes folder forbidden_regex why)
  file(GLOB_RECURSE files ${SOURCE_DIR}/${folder}/*.h ${SOURCE_DIR}/${folder}/*.cpp)
  foreach(file ${files})
    file(STRINGS ${file} lines REGEX "^[ \t]*#[ \t]*include")
    foreach(line ${lines})
      if(forbidden_regex AND line MATCHES "${forbidden_regex}")
        file(RELATIVE_PATH shown ${SOURCE_DIR} ${file})
        set(problems "${problems}\n  ${shown}: ${line} (${why})")
      endif()
      if(line MATCHES "[<\"]crackfx/([a-z0-9_]+\\.h)[>\"]")
        list(FIND base_headers ${CMAKE_MATCH_1} found)
        if(found EQUAL -1)
          file(RELATIVE_PATH shown ${SOURCE_DIR} ${file})
          set(problems "${problems}\n  ${shown}: ${line} (a core header: use crackfx::base only)")
        endif()
      endif()
    endforeach()
  endforeach()
  set(problems "${problems}" PARENT_SCOPE)
endfunction()

set(demo_headers "demo_[a-z_]+\\.h|draw2d\\.h|pictures?\\.h|picture_files\\.h|scene_kit\\.h")
check_includes(host "\"(${demo_headers})\"" "the host's library knows nothing of the demo")
check_includes(demo "" "")
if(problems)
  message(FATAL_ERROR "the parts include what they must not:${problems}")
endif()
message(STATUS "host/ and demo/ include of core only ${base_headers}; host/ nothing of demo/")
