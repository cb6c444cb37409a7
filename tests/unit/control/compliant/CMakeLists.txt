motion_test(control_compliant_test LABELS unit
  SOURCES compliant_mount_test.cpp servo_model_test.cpp model_fit_test.cpp information_filter_test.cpp
          learning_loop_test.cpp pose_force_law_test.cpp feedforward_file_test.cpp
  LIBS motion_control motion_control_io)
