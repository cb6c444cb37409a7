# A scripted stand-in for motiond's DDS side: for motionctl's parsing and for the DDS library's
# own transport properties (security, ROS 2 types, loopback sockets). It does not implement
# motiond's command rules; those are tested against motiond itself (dds_integration_test).
add_library(motion_dds_fake STATIC fake_motiond.cpp)
target_link_libraries(motion_dds_fake PUBLIC motion_dds PRIVATE motion_warnings)

# Command semantics and telemetry of motiond itself, over DDS.
motion_test(dds_integration_test LABELS integration SOURCES motiond_commands_test.cpp
            LIBS motion_dds motion_config motion_test_subprocess)
target_compile_definitions(dds_integration_test PRIVATE MOTIOND_PATH="$<TARGET_FILE:motiond>")
add_dependencies(dds_integration_test motiond)

# The ROS 2 reader's own types, from its own IDL copy (never the publisher's dds/idl).
motion_idl_types(motion_test_ros2_idl IDL ros2_idl/ros2_joint_state.idl OPTIONS -typeros2)
motion_test(dds_joint_state_test LABELS integration SOURCES joint_state_reader_test.cpp
            LIBS motion_dds_fake motion_test_ros2_idl)

motion_test(dds_security_test LABELS integration SOURCES security_test.cpp LIBS motion_dds_fake)
target_compile_definitions(dds_security_test PRIVATE MOTION_PKI_SCRIPT="${PROJECT_SOURCE_DIR}/tools/make-test-pki.sh")

motion_test(dds_motionctl_test LABELS integration SOURCES motionctl_test.cpp LIBS motion_dds_fake nlohmann_json::nlohmann_json)
target_compile_definitions(dds_motionctl_test PRIVATE MOTIONCTL_PATH="$<TARGET_FILE:motionctl>"
                           MOTION_PKI_SCRIPT="${PROJECT_SOURCE_DIR}/tools/make-test-pki.sh")
add_dependencies(dds_motionctl_test motionctl)

motion_test(dds_loopback_test LABELS integration SOURCES loopback_only_test.cpp LIBS motion_dds_fake)
