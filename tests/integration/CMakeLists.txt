# The allocation trap replaces the process's allocator, which the sanitizer runtimes own.
if(NOT MOTION_SANITIZE_ADDRESS AND NOT MOTION_SANITIZE_THREAD)
  motion_test(cycle_allocation_test LABELS integration
    SOURCES cycle_allocation_test.cpp
    LIBS motion_daemon motion_alloc_trap)
endif()

motion_test(motiond_cli_test LABELS integration
  SOURCES motiond_cli_test.cpp
  LIBS motion_config nlohmann_json::nlohmann_json)
target_compile_definitions(motiond_cli_test PRIVATE MOTIOND_PATH="$<TARGET_FILE:motiond>")
add_dependencies(motiond_cli_test motiond)
