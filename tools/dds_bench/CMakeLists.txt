add_executable(dds-bench main.cpp)
target_link_libraries(dds-bench PRIVATE motion_dds CLI11::CLI11 motion_warnings)
