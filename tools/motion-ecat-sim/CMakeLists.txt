# The segment model is a library so that host tests can run the master against it in memory.
add_library(motion_ecat_sim_segment STATIC coe_server.cpp dc_clock.cpp drive_application.cpp segment.cpp sii_image.cpp
  sim_slave.cpp)
target_link_libraries(motion_ecat_sim_segment PUBLIC motion_drivers PRIVATE motion_warnings)

add_executable(motion-ecat-sim main.cpp)
target_link_libraries(motion-ecat-sim PRIVATE motion_ecat_sim_segment motion_stop_signals CLI11::CLI11 motion_warnings)
# GCC 12 reports a false null dereference inside CLI11's inlined std::string code at -O2.
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
