# ctest script: the dynamic symbol table of the .ofx defines exactly the two OFX entry points.
# Usage: cmake -DNM=<nm> -DOFX=<path to CrackFX.ofx> -P check_exports.cmake
execute_process(COMMAND ${NM} -D --defined-only ${OFX}
  OUTPUT_VARIABLE table ERROR_VARIABLE errors RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${OFX}: ${errors}")
endif()
string(REGEX MATCHALL "[^\n]+" lines "${table}")
set(names "")
foreach(line IN LISTS lines)
  string(REGEX REPLACE "^.*[ \t]" "" name "${line}")
  list(APPEND names "${name}")
endforeach()
list(SORT names)
if(NOT names STREQUAL "OfxGetNumberOfPlugins;OfxGetPlugin")
  message(FATAL_ERROR "CrackFX.ofx exports [${names}], expected exactly "
                      "[OfxGetNumberOfPlugins;OfxGetPlugin]; check plugin/exports.map")
endif()
message(STATUS "exports: ${names}")
