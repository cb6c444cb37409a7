motion_test(control_compliant_test LABELS unit
  SOURCES compliant_mount_test.cpp servo_model_test.cpp model_fit_test.cpp information_filter_test.cpp
          learning_loop_test.cpp pose_force_law_test.cpp feedforward_file_test.cpp compliant_alloc_test.cpp
          compliant_force_law_test.cpp compliant_chain_plant_test.cpp compliant_chain_robot_test.cpp
          robot_model_choice_test.cpp
  LIBS motion_control motion_control_io motion_alloc_trap)
target_compile_definitions(control_compliant_test PRIVATE MOTION_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")
# The study's runs (identification, learning on three paths, the unseen path, the contact):
# their own label, left out of the sanitizer builds.
motion_test(control_compliant_study_test LABELS study
  SOURCES compliant_study_test.cpp
  LIBS motion_control)
add_test(NAME motion_sim_compliant_claims COMMAND motion-sim compliant)
set_tests_properties(motion_sim_compliant_claims PROPERTIES LABELS "study")
# The same study with the 6-axis chain as the carrier (about 12 s).
add_test(NAME motion_sim_compliant_chain_claims COMMAND motion-sim compliant --carrier chain)
set_tests_properties(motion_sim_compliant_chain_claims PROPERTIES LABELS "study")
