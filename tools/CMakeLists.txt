add_subdirectory(soak)
