add_subdirectory(motion-sim)
