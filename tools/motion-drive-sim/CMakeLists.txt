add_executable(motion-drive-sim main.cpp drive_node.cpp)
target_link_libraries(motion-drive-sim PRIVATE motion_drivers CLI11::CLI11 motion_warnings)
# GCC 12 reports a false null dereference inside CLI11's inlined std::string code at -O2.
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
