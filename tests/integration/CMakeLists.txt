motion_test(cycle_allocation_test LABELS integration
  SOURCES cycle_allocation_test.cpp
  LIBS motion_daemon motion_alloc_trap)
target_compile_definitions(cycle_allocation_test PRIVATE MOTION_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/config/examples")

motion_test(motiond_cli_test LABELS integration
  SOURCES motiond_cli_test.cpp
  LIBS motion_config motion_test_subprocess nlohmann_json::nlohmann_json)
target_compile_definitions(motiond_cli_test PRIVATE MOTIOND_PATH="$<TARGET_FILE:motiond>")
add_dependencies(motiond_cli_test motiond)

motion_test(example_configs_test LABELS integration
  SOURCES example_configs_test.cpp model_mismatch_test.cpp
  LIBS motion_daemon)
target_compile_definitions(example_configs_test PRIVATE MOTION_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/config/examples"
  MOTION_CONFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}/config")

motion_test(jog_deadline_test LABELS integration
  SOURCES jog_deadline_test.cpp
  LIBS motion_daemon)

motion_test(group_motion_commands_test LABELS integration
  SOURCES group_motion_commands_test.cpp
  LIBS motion_daemon)

motion_test(motiond_dds_test LABELS integration
  SOURCES motiond_dds_test.cpp
  LIBS motion_config motion_test_subprocess nlohmann_json::nlohmann_json)
target_compile_definitions(motiond_dds_test PRIVATE MOTIOND_PATH="$<TARGET_FILE:motiond>"
  MOTIONCTL_PATH="$<TARGET_FILE:motionctl>" MOTION_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/config/examples")
add_dependencies(motiond_dds_test motiond motionctl)

# The cycle as the assembly builds it, on in-process buses: drive modes on a CANopen segment of
# simulated nodes, and bumpless enable (on the simulated arm and on an axis that coasts).
motion_test(daemon_cycle_test LABELS integration
  SOURCES can_drive_modes_test.cpp bumpless_enable_test.cpp
  LIBS motion_daemon motion_drive_sim_node)
if(TARGET motion-bench)
  motion_test(motion_bench_cli_test LABELS integration
    SOURCES motion_bench_cli_test.cpp
    LIBS motion_test_subprocess nlohmann_json::nlohmann_json)
  target_compile_definitions(motion_bench_cli_test PRIVATE MOTION_BENCH_PATH="$<TARGET_FILE:motion-bench>")
  add_dependencies(motion_bench_cli_test motion-bench)
endif()

# The delta-3 example's circle through the cycle, held to the bound its gains give.
motion_test(delta_circle_test LABELS integration
  SOURCES delta_circle_test.cpp
  LIBS motion_daemon)
target_compile_definitions(delta_circle_test PRIVATE MOTION_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/config/examples")

# The UR5-like arm on the table under Cartesian impedance, for minutes of simulated time: the
# series-spring force at rest, then a force target reached without overshoot.
motion_test(ur5_impedance_test LABELS integration
  SOURCES ur5_impedance_test.cpp
  LIBS motion_daemon)
target_compile_definitions(ur5_impedance_test PRIVATE MOTION_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/config/examples")

# The compliant-sensor cell's gantry under law compliant_force: free motion with and without the
# learned feedforward, a force target held, and mismatched feedforward files refused at the key.
motion_test(compliant_gantry_test LABELS integration
  SOURCES compliant_gantry_test.cpp
  LIBS motion_daemon)
target_compile_definitions(compliant_gantry_test PRIVATE MOTION_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/config/examples")
