motion_test(daemon_test LABELS unit
  SOURCES watchdog_test.cpp rt_self_check_test.cpp event_flood_test.cpp law_guard_test.cpp
    canopen_config_check_test.cpp overrun_log_test.cpp
  LIBS motion_daemon)
target_compile_definitions(daemon_test PRIVATE MOTION_CONFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}/config")

motion_test(flight_recorder_test LABELS unit
  SOURCES flight_recorder_test.cpp
  LIBS motion_daemon)

motion_test(flight_recorder_alloc_test LABELS unit
  SOURCES flight_recorder_alloc_test.cpp
  LIBS motion_daemon motion_alloc_trap)
