motion_test(daemon_test LABELS unit
  SOURCES watchdog_test.cpp rt_self_check_test.cpp event_flood_test.cpp law_guard_test.cpp
    canopen_config_check_test.cpp ethercat_config_check_test.cpp overrun_log_test.cpp delta_config_check_test.cpp
    cartesian_line_plan_test.cpp group_model_test.cpp impedance_config_check_test.cpp
  LIBS motion_daemon)
target_compile_definitions(daemon_test PRIVATE MOTION_CONFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}/config")

motion_test(flight_recorder_test LABELS unit
  SOURCES flight_recorder_test.cpp
  LIBS motion_daemon)

motion_test(flight_recorder_alloc_test LABELS unit
  SOURCES flight_recorder_alloc_test.cpp
  LIBS motion_cycle motion_alloc_trap)

# daemon/cycle reaches rt/, control/, drivers/, Eigen and the standard library only: its own
# includes and every header the compiler reaches from its sources.
add_test(NAME cycle_includes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cycle_includes_check.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER}
          ${EIGEN3_INCLUDE_DIR})
set_tests_properties(cycle_includes PROPERTIES LABELS unit TIMEOUT 120)

# The excitation command's Fourier series, played by the reference generator (and its allocation trap).
motion_test(excitation_source_test LABELS unit
  SOURCES excitation_source_test.cpp
  LIBS motion_cycle motion_alloc_trap)

# motiond's identification run (motionctl identify) without the cycle: the command it sends,
# samples from the model's own dynamics, NaN cycles, a stop, a run too poorly excited.
motion_test(identification_run_test LABELS unit
  SOURCES identification_run_test.cpp
  LIBS motion_daemon)
target_compile_definitions(identification_run_test PRIVATE MOTION_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots"
  MOTION_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/config/examples")
