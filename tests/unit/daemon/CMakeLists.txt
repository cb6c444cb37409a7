motion_test(daemon_test LABELS unit
  SOURCES watchdog_test.cpp rt_self_check_test.cpp event_flood_test.cpp law_guard_test.cpp
  LIBS motion_daemon)

# Separate: it links the allocation trap, which replaces the process's allocator.
motion_test(flight_recorder_test LABELS unit
  SOURCES flight_recorder_test.cpp
  LIBS motion_daemon motion_alloc_trap)
