add_subdirectory(motion-sim)
add_subdirectory(bench)
