add_subdirectory(motion-sim)
add_subdirectory(bench)
add_subdirectory(motionctl)
add_subdirectory(dds_bench)
