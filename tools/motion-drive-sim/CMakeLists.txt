# The node logic is a library so that host tests can run it against the master without CAN.
add_library(motion_drive_sim_node STATIC drive_node.cpp)
target_link_libraries(motion_drive_sim_node PUBLIC motion_drivers PRIVATE motion_warnings)

add_executable(motion-drive-sim main.cpp)
target_link_libraries(motion-drive-sim PRIVATE motion_drive_sim_node motion_stop_signals CLI11::CLI11 motion_warnings)
# GCC 12 reports a false null dereference inside CLI11's inlined std::string code at -O2.
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
