add_subdirectory(motionctl)
