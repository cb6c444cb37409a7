find_package(GTest REQUIRED)
include(GoogleTest)

# motion_suites builds what the unit and integration labels run (their GoogleTest executables,
# motiond, motionctl, motion-sim) and nothing else: what a sanitizer build needs.
add_custom_target(motion_suites)

# One precompiled GoogleTest + Eigen for every test program (cmake/precompiled_headers.cmake).
if(MOTION_USE_PCH)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/motion_test_pch.cpp "// the precompiled headers' own translation unit\n")
  add_library(motion_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/motion_test_pch.cpp)
  target_link_libraries(motion_test_pch PRIVATE GTest::gtest Eigen3::Eigen motion_warnings)
  target_compile_features(motion_test_pch PRIVATE cxx_std_20)
  target_precompile_headers(motion_test_pch PRIVATE <gtest/gtest.h> <Eigen/Core> <cmath> <string> <vector>)
endif()

# motion_test(<name> LABELS <label> SOURCES <files...> LIBS <targets...>)
# One GoogleTest executable in build/bin, registered with ctest test by test under its label.
# Every test has a time limit: a hang fails that test in two minutes instead of stalling the run.
function(motion_test name)
  cmake_parse_arguments(MT "" "LABELS" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${MT_SOURCES})
  target_link_libraries(${name} PRIVATE ${MT_LIBS} GTest::gtest GTest::gtest_main motion_warnings)
  if(MOTION_USE_PCH)
    target_precompile_headers(${name} REUSE_FROM motion_test_pch)
    target_compile_options(${name} PRIVATE ${MOTION_PCH_OPTIONS})
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${MT_LABELS} TIMEOUT 120 DISCOVERY_TIMEOUT 60)
  if(MT_LABELS MATCHES "^(unit|integration)$")
    add_dependencies(motion_suites ${name})
  endif()
endfunction()

add_subdirectory(support)
add_subdirectory(unit/rt)
# The suites of the numerical libraries and the config loader start no thread, so a data race
# cannot happen in them: a ThreadSanitizer build leaves them out (they run under ASan+UBSan).
if(NOT MOTION_SANITIZE_THREAD)
  add_subdirectory(unit/control)
  add_subdirectory(unit/control/flexible)
  add_subdirectory(unit/control/compliant)
  add_subdirectory(unit/control/kinematics)
  add_subdirectory(unit/control/identification)
  add_subdirectory(unit/config)
endif()
add_subdirectory(unit/drivers)
add_subdirectory(unit/ethercat)
add_subdirectory(unit/daemon)
add_subdirectory(unit/dds)
add_subdirectory(integration)
add_subdirectory(integration/identification)
add_subdirectory(integration/service)
add_subdirectory(integration/dds)
add_subdirectory(hil)
add_subdirectory(netns)
