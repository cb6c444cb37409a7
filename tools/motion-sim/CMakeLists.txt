add_executable(motion-sim main.cpp tracking_study.cpp disturbed_plant.cpp)
target_link_libraries(motion-sim PRIVATE motion_control CLI11::CLI11 motion_warnings)
# GCC 12 flags a false null dereference inside CLI11's inlined string splitting.
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
