# Precompiled headers, compiled once per build and reused by every target of their kind:
#   - Eigen (<Eigen/Core>) for the libraries built on it: motion_control compiles it, motion_drivers,
#     motion_cycle and motion_assembly reuse it;
#   - GoogleTest and Eigen for every test program (motion_test_pch compiles it).
# GCC (the build the README's commands make) and Clang (the sanitizer and fuzzing builds, where a
# precompiled Eigen and GoogleTest take about 30 % off each test's compilation). A build with a
# compiler launcher (ccache) does without by default: ccache
# does not cache a compilation that reads a precompiled header, and sharing its cache across
# build trees saves more. MOTION_PCH=ON/OFF decides either way.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(motion_pch_default OFF)
else()
  set(motion_pch_default ON)
endif()
option(MOTION_PCH "Precompile the Eigen and GoogleTest headers (GCC and Clang builds)" ${motion_pch_default})
if(MOTION_PCH AND CMAKE_CXX_COMPILER_ID MATCHES "^(GNU|Clang)$")
  set(MOTION_USE_PCH ON)
else()
  set(MOTION_USE_PCH OFF)
endif()

# GCC 12 loses, for headers read from a precompiled header, that they are system headers, and
# then reports libstdc++'s known false -Warray-bounds and -Wstringop-overflow/-overread on
# std::string concatenation (GCC PR 105329) in the code that inlines it; the same code compiled without the PCH is clean. The test
# programs build strings everywhere, so they take this option with the PCH; the libraries are
# clean without it.
set(MOTION_PCH_OPTIONS)
if(MOTION_USE_PCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set(MOTION_PCH_OPTIONS -Wno-array-bounds -Wno-stringop-overflow -Wno-stringop-overread)
endif()

# motion_eigen_pch(<target>): <target> compiles the Eigen header set; motion_eigen_pch(<target>
# REUSE <donor>) reuses <donor>'s, which needs the same compile options and definitions.
function(motion_eigen_pch target)
  cmake_parse_arguments(PCH "" "REUSE" "" ${ARGN})
  if(NOT MOTION_USE_PCH)
    return()
  endif()
  if(PCH_REUSE)
    target_precompile_headers(${target} REUSE_FROM ${PCH_REUSE})
  else()
    target_precompile_headers(${target} PRIVATE <Eigen/Core> <array> <cmath> <cstdint> <string> <vector>)
  endif()
endfunction()
