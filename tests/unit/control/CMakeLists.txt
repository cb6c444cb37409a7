motion_test(control_foundation_test LABELS unit
  SOURCES two_link_arm_test.cpp pid_test.cpp quintic_test.cpp
  LIBS motion_control)

find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)

motion_test(chain_dynamics_test LABELS unit
  SOURCES chain_dynamics_test.cpp independent_axes_test.cpp chain_fixtures.cpp
  LIBS motion_control motion_control_io)
target_compile_definitions(chain_dynamics_test PRIVATE MOTION_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")

motion_test(chain_kdl_test LABELS unit
  SOURCES chain_kdl_test.cpp chain_fixtures.cpp ${PROJECT_SOURCE_DIR}/tools/bench/kdl_chain.cpp
  LIBS motion_control motion_control_io ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES})
target_include_directories(chain_kdl_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(chain_kdl_test PRIVATE MOTION_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")

motion_test(chain_loader_test LABELS unit
  SOURCES chain_loader_test.cpp
  LIBS motion_control motion_control_io)
target_compile_definitions(chain_loader_test PRIVATE MOTION_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")

motion_test(laws_test LABELS unit
  SOURCES laws_test.cpp chain_fixtures.cpp
  LIBS motion_control)

motion_test(estimation_test LABELS unit
  SOURCES estimation_test.cpp
  LIBS motion_control)

motion_test(trajectory_test LABELS unit
  SOURCES trajectory_test.cpp
  LIBS motion_control)

motion_test(control_alloc_test LABELS unit
  SOURCES alloc_test.cpp chain_fixtures.cpp
  LIBS motion_control motion_control_io motion_alloc_trap)
target_compile_definitions(control_alloc_test PRIVATE MOTION_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")

# The tracking study's claims, computed from the runs: what each law should do with an exact
# model, inside and beyond the robust law's stated uncertainty class, and under mismatches no
# regressor represents (coupling 2 -> 1, friction, payload). motion-sim exits non-zero when one fails.
add_test(NAME motion_sim_tracking_claims COMMAND motion-sim tracking --duration 6)
set_tests_properties(motion_sim_tracking_claims PROPERTIES LABELS "unit;sim")
add_dependencies(motion_suites motion-sim)

motion_test(environment_test LABELS unit
  SOURCES contact_plane_test.cpp environment_test.cpp force_torque_sensor_test.cpp contact_plant_test.cpp
  LIBS motion_control)

# Task space and interaction: serial kinematics, the Cartesian impedance law in closed loop on
# the UR5, the step-response fit the free-space checks use, and the allocation trap around them.
motion_test(impedance_test LABELS unit
  SOURCES serial_kinematics_test.cpp cartesian_impedance_test.cpp second_order_fit_test.cpp sampled_gain_limit_test.cpp
          impedance_alloc_test.cpp impedance_harness.cpp ur5_fixture.cpp chain_fixtures.cpp
  LIBS motion_control motion_control_io motion_drivers motion_alloc_trap)
target_compile_definitions(impedance_test PRIVATE MOTION_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")

# The impedance study's checks (the target second-order system, the series-spring force, the
# force loop with and without unmodelled friction, the sensorless case that should lose),
# computed from its runs on the UR5 and the delta-3: motion-sim exits non-zero when one fails.
add_test(NAME motion_sim_impedance_claims COMMAND motion-sim impedance)
set_tests_properties(motion_sim_impedance_claims PROPERTIES LABELS "study;sim" TIMEOUT 300)
