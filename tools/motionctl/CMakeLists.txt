add_executable(motionctl main.cpp identify_run.cpp recording.cpp stats_view.cpp status_view.cpp stop_signals.cpp)
target_link_libraries(motionctl PRIVATE motion_dds motion_drivers CLI11::CLI11 nlohmann_json::nlohmann_json motion_warnings)
