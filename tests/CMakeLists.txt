find_package(GTest REQUIRED)
include(GoogleTest)

# motion_test(<name> LABELS <label...> SOURCES <files...> LIBS <targets...>)
# One GoogleTest executable in build/bin, registered with ctest test by test under its labels.
function(motion_test name)
  cmake_parse_arguments(MT "" "" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${MT_SOURCES})
  target_link_libraries(${name} PRIVATE ${MT_LIBS} GTest::gtest GTest::gtest_main motion_warnings)
  gtest_discover_tests(${name} PROPERTIES LABELS "${MT_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(support)
add_subdirectory(unit/rt)
add_subdirectory(unit/control)
add_subdirectory(unit/drivers)
add_subdirectory(unit/config)
add_subdirectory(integration)
add_subdirectory(hil)
