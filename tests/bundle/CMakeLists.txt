# Tests of the OpenFX headers and of the CrackFX.ofx.bundle binary (no host involved).

# The headers compile from C and from C++ and keep the layout of the specification.
add_executable(test_ofx_headers_c test_ofx_headers_c.c)
set_target_properties(test_ofx_headers_c PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
add_executable(test_ofx_headers_cpp test_ofx_headers_cpp.cpp)
foreach(t test_ofx_headers_c test_ofx_headers_cpp)
  target_link_libraries(${t} PRIVATE crackfx::openfx)
  crackfx_target_options(${t})
  add_test(NAME ${t} COMMAND ${t})
  set_tests_properties(${t} PROPERTIES LABELS "unit;bundle")
endforeach()
