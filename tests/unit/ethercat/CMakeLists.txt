# Unit tests of the EtherCAT master against the simulated segment in memory (labels unit and
# ethercat: they also run under the sanitizers).
add_executable(ethercat_test frame_test.cpp coe_sii_test.cpp dc_test.cpp bus_test.cpp)
target_link_libraries(ethercat_test PRIVATE motion_ecat_sim_segment motion_alloc_trap GTest::gtest GTest::gtest_main
  motion_warnings)
gtest_discover_tests(ethercat_test PROPERTIES LABELS "unit;ethercat" TIMEOUT 120 DISCOVERY_TIMEOUT 60)
add_dependencies(motion_suites ethercat_test)
