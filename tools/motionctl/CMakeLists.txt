add_executable(motionctl main.cpp identify_run.cpp recording.cpp stats_view.cpp status_view.cpp)
target_link_libraries(motionctl PRIVATE motion_dds motion_stop_signals motion_drivers CLI11::CLI11 nlohmann_json::nlohmann_json motion_warnings)
