motion_test(dds_command_validation_test LABELS unit SOURCES command_validation_test.cpp LIBS motion_dds)
motion_test(dds_test_domain_test LABELS unit SOURCES test_domain_test.cpp)
target_include_directories(dds_test_domain_test PRIVATE ${PROJECT_SOURCE_DIR})
motion_test(dds_wire_test LABELS unit SOURCES wire_conversion_test.cpp transport_profile_test.cpp LIBS motion_dds)
