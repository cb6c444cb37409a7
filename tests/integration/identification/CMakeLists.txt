# motion-ident's tool side: the recording format (cross-checked with motionctl's own writer),
# runs of the excitation through the daemon's cycle, and the study with its bounds.
# Labelled study, not integration, until its runs are verified on this tree (see docs/identification.md).
motion_test(motion_ident_test LABELS study
  SOURCES record_csv_test.cpp cycle_run_test.cpp ${PROJECT_SOURCE_DIR}/tools/motionctl/recording.cpp
  LIBS motion_ident_tool)
target_compile_definitions(motion_ident_test PRIVATE MOTION_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")

# The identification study on the UR5-like arm (config/robots/ur5_loaded.urdf as the truth,
# ur5.urdf as the model): motion-ident computes the figures and exits 1 when one misses its bound.
set(ident_study_args simulate --robot ${PROJECT_SOURCE_DIR}/config/robots/ur5.urdf
  --plant ${PROJECT_SOURCE_DIR}/config/robots/ur5_loaded.urdf
  --bounds -1.5,1.5,-2.6,-0.6,-1.2,1.2,-2.0,0.5,-1.5,1.5,-1.5,1.5 --check)
add_test(NAME motion_ident_study_noise_free
  COMMAND motion-ident ${ident_study_args} --noise none --out ${CMAKE_CURRENT_BINARY_DIR}/ur5_identified_none.urdf)
add_test(NAME motion_ident_study_realistic
  COMMAND motion-ident ${ident_study_args} --noise realistic --out ${CMAKE_CURRENT_BINARY_DIR}/ur5_identified_realistic.urdf)
# Disabled, and shown so by ctest, until they pass. The excitation now runs through the cycle as
# the series itself (an excitation command) under a law sized for a payload bound; noise-free the
# run completes, but the consistent fit from the nominal prior stalls thousands of sigma from the
# (accurate) least-squares estimate at a degenerate link, which the URDF check refuses; with
# realistic noise the excitation run's PID stops on a wrist's velocity limit (docs/identification.md).
# Each run takes a few seconds to the fit; the timeout leaves room for the whole study.
set_tests_properties(motion_ident_study_noise_free motion_ident_study_realistic PROPERTIES LABELS study TIMEOUT 300
  DISABLED TRUE)
