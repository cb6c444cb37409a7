add_subdirectory(motionctl)
add_subdirectory(dds_bench)
