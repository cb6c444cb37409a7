add_subdirectory(motion-drive-sim)
