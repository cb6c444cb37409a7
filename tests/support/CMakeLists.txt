add_library(motion_alloc_trap STATIC alloc_trap.cpp)
target_include_directories(motion_alloc_trap PUBLIC ${PROJECT_SOURCE_DIR})

add_library(motion_test_subprocess STATIC subprocess.cpp)
target_include_directories(motion_test_subprocess PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(motion_test_subprocess PUBLIC Threads::Threads PRIVATE motion_warnings)
