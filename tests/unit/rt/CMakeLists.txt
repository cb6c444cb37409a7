motion_test(rt_test LABELS unit
  SOURCES spsc_queue_test.cpp histogram_test.cpp signed_histogram_test.cpp cycle_loop_test.cpp
  LIBS motion_rt)
