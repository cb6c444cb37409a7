motion_test(sim_bus_test LABELS unit
  SOURCES sim_bus_test.cpp compliant_cell_bus_test.cpp
  LIBS motion_drivers)

motion_test(cia402_test LABELS unit
  SOURCES cia402_state_machine_test.cpp cia402_mode_scaling_test.cpp
  LIBS motion_drivers)
motion_test(canopen_test LABELS unit
  SOURCES canopen_sdo_test.cpp canopen_pdo_test.cpp canopen_messages_test.cpp
          canopen_bus_load_test.cpp canopen_clock_sync_test.cpp canopen_wall_clock_offset_test.cpp
  LIBS motion_drivers)
motion_test(canopen_bus_test LABELS unit
  SOURCES canopen_bus_test.cpp
  LIBS motion_drivers motion_alloc_trap)
motion_test(canopen_closed_loop_test LABELS unit
  SOURCES canopen_closed_loop_test.cpp
  LIBS motion_drive_sim_node)
