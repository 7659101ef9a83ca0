cmake_minimum_required(VERSION 3.20)
project(crackfx VERSION 0.1.0 LANGUAGES C CXX)

# Build options. Tests are on by default only when crackfx is the top-level project.
option(CRACKFX_BUILD_TESTS "Build the unit, integration and render tests" ${PROJECT_IS_TOP_LEVEL})
option(CRACKFX_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(CRACKFX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CRACKFX_WERROR "Treat warnings in crackfx's own code as errors" ON)
# libFuzzer targets (tests/fuzz): needs clang; builds everything with ASan, UBSan and fuzzer
# coverage, so use a folder of its own (tests/fuzz/run.sh configures build-fuzz).
option(CRACKFX_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
set(CRACKFX_OFX_INSTALL_DIR "/usr/OFX/Plugins" CACHE PATH
    "Where `cmake --install` puts CrackFX.ofx.bundle (the standard OFX plugin folder)")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(CrackfxCompileOptions)
include(CrackfxDependencies)

# Every build tree has the same layout: bin/crackfx and plugins/CrackFX.ofx.bundle, so the
# host finds the bundle next to itself (../plugins) without any environment.
set(CRACKFX_BIN_DIR "${CMAKE_BINARY_DIR}/bin")
set(CRACKFX_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins")

# Before any add_subdirectory: every folder may register tests.
if(CRACKFX_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

add_subdirectory(openfx)
add_subdirectory(core)
add_subdirectory(plugin)
add_subdirectory(host)
add_subdirectory(demo)
add_subdirectory(app)

if(CRACKFX_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(CRACKFX_BUILD_TESTS)
  add_subdirectory(tests)
elseif(CRACKFX_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
