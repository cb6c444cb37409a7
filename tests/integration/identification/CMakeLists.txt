# motion-ident's tool side: the recording format (cross-checked with motionctl's own writer),
# runs of the excitation through the daemon's cycle, and the study with its bounds.
motion_test(motion_ident_test LABELS integration
  SOURCES record_csv_test.cpp cycle_run_test.cpp tracking_gains_test.cpp predicted_error_test.cpp ${PROJECT_SOURCE_DIR}/tools/motionctl/recording.cpp
  LIBS motion_ident_tool)
target_compile_definitions(motion_ident_test PRIVATE MOTION_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")

# The identification study on the UR5-like arm (config/robots/ur5_loaded.urdf as the truth,
# ur5.urdf as the model): motion-ident computes the figures and exits 1 when one misses its bound.
set(ident_study_args simulate --robot ${PROJECT_SOURCE_DIR}/config/robots/ur5.urdf
  --plant ${PROJECT_SOURCE_DIR}/config/robots/ur5_loaded.urdf
  --bounds -1.5,1.5,-2.6,-0.6,-1.2,1.2,-2.0,0.5,-1.5,1.5,-1.5,1.5 --check
  # What the operator knows of the tool mounted: 1 to 2 kg, a body of about 6.5 cm radius whose
  # centre is 14 cm out along the last axis (the truth carries 1.5 kg there).
  --payload-bound 2 --payload-min 1 --payload-radius 0.065 --payload-offset 0.14)
add_test(NAME motion_ident_study_noise_free
  COMMAND motion-ident ${ident_study_args} --noise none --out ${CMAKE_CURRENT_BINARY_DIR}/ur5_identified_none.urdf)
add_test(NAME motion_ident_study_realistic
  COMMAND motion-ident ${ident_study_args} --noise realistic --periods-auto --out ${CMAKE_CURRENT_BINARY_DIR}/ur5_identified_realistic.urdf)
# The noise-free run takes a few seconds. The realistic one excites for as long as its first
# three periods' covariance says the noisiest joint needs (two sigma within the 3 % bound: some
# 300 periods, 50 simulated minutes), about three and a half minutes here.
set_tests_properties(motion_ident_study_noise_free PROPERTIES LABELS study TIMEOUT 300)
set_tests_properties(motion_ident_study_realistic PROPERTIES LABELS study TIMEOUT 900)
set_tests_properties(motion_ident_study_noise_free PROPERTIES FIXTURES_SETUP ur5_identified)

# The noise-free study's URDF as a group's model in the daemon's cycle.
add_executable(identified_model_test identified_model_test.cpp)
target_link_libraries(identified_model_test PRIVATE motion_daemon GTest::gtest GTest::gtest_main motion_warnings)
target_compile_definitions(identified_model_test PRIVATE MOTION_CONFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}/config"
  MOTION_IDENTIFIED_URDF="${CMAKE_CURRENT_BINARY_DIR}/ur5_identified_none.urdf")
add_test(NAME identified_model_tracks COMMAND identified_model_test)
set_tests_properties(identified_model_tracks PROPERTIES LABELS study FIXTURES_REQUIRED ur5_identified TIMEOUT 120)

# motionctl identify against the real motiond on the simulated UR5-like arm, over DDS: the URDF it
# writes, the recording motionctl record takes beside it, motion-ident fit on that recording, and
# the refusals and a stop.
motion_test(motiond_identify_test LABELS integration
  SOURCES motiond_identify_test.cpp
  LIBS motion_ident_tool motion_test_subprocess nlohmann_json::nlohmann_json)
target_compile_definitions(motiond_identify_test PRIVATE MOTIOND_PATH="$<TARGET_FILE:motiond>"
  MOTIONCTL_PATH="$<TARGET_FILE:motionctl>" MOTION_IDENT_PATH="$<TARGET_FILE:motion-ident>"
  MOTION_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")
add_dependencies(motiond_identify_test motiond motionctl motion-ident)
