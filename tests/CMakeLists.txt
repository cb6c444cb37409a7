find_package(GTest REQUIRED)
include(GoogleTest)

# motion_suites builds what the unit and integration labels run (their GoogleTest executables,
# motiond, motionctl, motion-sim) and nothing else: what a sanitizer build needs.
add_custom_target(motion_suites)

# motion_test(<name> LABELS <label> SOURCES <files...> LIBS <targets...>)
# One GoogleTest executable in build/bin, registered with ctest test by test under its label.
# Every test has a time limit: a hang fails that test in two minutes instead of stalling the run.
function(motion_test name)
  cmake_parse_arguments(MT "" "LABELS" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${MT_SOURCES})
  target_link_libraries(${name} PRIVATE ${MT_LIBS} GTest::gtest GTest::gtest_main motion_warnings)
  gtest_discover_tests(${name} PROPERTIES LABELS ${MT_LABELS} TIMEOUT 120 DISCOVERY_TIMEOUT 60)
  if(MT_LABELS MATCHES "^(unit|integration)$")
    add_dependencies(motion_suites ${name})
  endif()
endfunction()

add_subdirectory(support)
add_subdirectory(unit/rt)
add_subdirectory(unit/control)
add_subdirectory(unit/control/flexible)
add_subdirectory(unit/control/compliant)
add_subdirectory(unit/control/kinematics)
add_subdirectory(unit/control/identification)
add_subdirectory(unit/drivers)
add_subdirectory(unit/ethercat)
add_subdirectory(unit/config)
add_subdirectory(unit/daemon)
add_subdirectory(unit/dds)
add_subdirectory(integration)
add_subdirectory(integration/identification)
add_subdirectory(integration/service)
add_subdirectory(integration/dds)
add_subdirectory(hil)
add_subdirectory(netns)
