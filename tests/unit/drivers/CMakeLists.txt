motion_test(cia402_test LABELS unit
  SOURCES cia402_state_machine_test.cpp cia402_mode_scaling_test.cpp
  LIBS motion_drivers)
