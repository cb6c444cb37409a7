# Unit tests of the EtherCAT master against the simulated segment in memory, labelled unit (so the
# sanitizer builds run them) and ethercat. Discovered tests take one label list from
# gtest_discover_tests, so the second label is added by an include file ctest reads after it.
add_executable(ethercat_test frame_test.cpp coe_sii_test.cpp dc_test.cpp bus_test.cpp)
target_link_libraries(ethercat_test PRIVATE motion_ecat_sim_segment motion_alloc_trap GTest::gtest GTest::gtest_main
  motion_warnings)
gtest_discover_tests(ethercat_test TEST_LIST ethercat_unit_tests PROPERTIES LABELS unit TIMEOUT 120
  DISCOVERY_TIMEOUT 60)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/ethercat_labels.cmake
  "set_tests_properties(\${ethercat_unit_tests} PROPERTIES LABELS \"unit;ethercat\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/ethercat_labels.cmake)
add_dependencies(motion_suites ethercat_test)
