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

# The tracking study's physics claims (CTC beats PID with an exact model; adaptive and robust
# beat CTC under a bias; adaptive beats CTC under the modelled coupling), computed from the runs:
# motion-sim exits non-zero when one fails.
add_test(NAME motion_sim_tracking_claims COMMAND motion-sim tracking --duration 6)
set_tests_properties(motion_sim_tracking_claims PROPERTIES LABELS "unit;sim")
add_dependencies(motion_suites motion-sim)

motion_test(environment_test LABELS unit
  SOURCES contact_plane_test.cpp
  LIBS motion_control)
