motion_test(sim_bus_test LABELS unit
  SOURCES sim_bus_test.cpp
  LIBS motion_drivers)
