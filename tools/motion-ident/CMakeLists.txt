# motion-ident: identification of dynamic parameters. The simulated runs go through the daemon's
# own axis group and motion cycle, so it links the daemon's library.
add_library(motion_ident_tool STATIC cycle_run.cpp tracking_gains.cpp sensed_bus.cpp record_csv.cpp report.cpp commands.cpp)
target_link_libraries(motion_ident_tool PUBLIC motion_identification motion_daemon motion_control_io PRIVATE motion_warnings)
add_executable(motion-ident main.cpp)
target_link_libraries(motion-ident PRIVATE motion_ident_tool CLI11::CLI11 motion_warnings)
# GCC 12 reports a false "potential null pointer dereference" inside CLI11 (see motion-sim).
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
