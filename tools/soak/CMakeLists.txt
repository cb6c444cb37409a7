# motion-soak: a bounded soak with random faults (a tool, not a test; docs/faults.md row 20).
add_executable(motion-soak soak_main.cpp fault_injector.cpp)
target_link_libraries(motion-soak PRIVATE motion_daemon CLI11::CLI11 nlohmann_json::nlohmann_json motion_warnings)
install(TARGETS motion-soak RUNTIME DESTINATION bin)
