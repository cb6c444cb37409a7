add_library(motion_alloc_trap STATIC alloc_trap.cpp)
target_include_directories(motion_alloc_trap PUBLIC ${PROJECT_SOURCE_DIR})
