# EtherCAT in network namespaces: the master in one, motion-ecat-sim in the other, joined by a
# veth pair each test makes and removes (root: ip netns, AF_PACKET). RUN_SERIAL: the timing tests
# measure cycles, so they do not share the two cores with each other.
add_executable(ethercat_netns_test ethercat_netns_test.cpp netns_master.cpp veth_pair.cpp)
target_link_libraries(ethercat_netns_test PRIVATE motion_drivers motion_test_subprocess GTest::gtest GTest::gtest_main
  Threads::Threads motion_warnings)
add_dependencies(ethercat_netns_test motion-ecat-sim)
gtest_discover_tests(ethercat_netns_test PROPERTIES LABELS ethercat TIMEOUT 120 RUN_SERIAL TRUE DISCOVERY_TIMEOUT 60)

# motiond itself on simulated slaves across the pair (config/examples/ethercat/two_drives.yaml);
# motionctl reads its motiond/stats over DDS inside the master's namespace.
add_executable(motiond_netns_test motiond_netns_test.cpp netns_master.cpp veth_pair.cpp)
target_link_libraries(motiond_netns_test PRIVATE motion_drivers motion_test_subprocess GTest::gtest GTest::gtest_main
  nlohmann_json::nlohmann_json Threads::Threads motion_warnings)
target_compile_definitions(motiond_netns_test PRIVATE MOTION_CONFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}/config")
add_dependencies(motiond_netns_test motion-ecat-sim motiond motionctl)
gtest_discover_tests(motiond_netns_test PROPERTIES LABELS ethercat TIMEOUT 120 RUN_SERIAL TRUE DISCOVERY_TIMEOUT 60)
