# Task space and the delta robots: kinematics, delta dynamics, Cartesian paths, robot files,
# the allocation trap around their cycle-time calls, and the benchmarks' peers agreeing with
# ours (one executable).
motion_test(kinematics_test LABELS unit
  SOURCES delta3_kinematics_test.cpp hexa_kinematics_test.cpp delta3_dynamics_test.cpp
          cartesian_trajectory_test.cpp delta3_loader_test.cpp kinematics_alloc_test.cpp motion_kin_test.cpp
          bench_peer_agreement_test.cpp ${PROJECT_SOURCE_DIR}/tools/bench/delta3_reference.cpp
          ${PROJECT_SOURCE_DIR}/tools/bench/hexa_minpack_fk.cpp
  LIBS motion_control motion_control_io motion_alloc_trap motion_test_subprocess)
target_compile_definitions(kinematics_test PRIVATE MOTION_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots"
  MOTION_KIN_PATH="$<TARGET_FILE:motion-kin>")
add_dependencies(kinematics_test motion-kin)

# The delta study's physics claims (CTC beats PID with the exact model; adaptive and robust beat
# CTC under noise and bias; robust stays within its ultimate bound under coupling; the report's
# simplified model costs CTC), computed from the runs: motion-sim exits non-zero when one fails.
add_test(NAME motion_sim_delta_claims COMMAND motion-sim delta)
set_tests_properties(motion_sim_delta_claims PROPERTIES LABELS "study;sim" TIMEOUT 600)
