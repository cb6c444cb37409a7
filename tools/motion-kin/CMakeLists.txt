# motion-kin: delta-3 kinematics by hand from a robot file.
add_executable(motion-kin main.cpp)
target_link_libraries(motion-kin PRIVATE motion_control motion_control_io CLI11::CLI11 motion_warnings)
# GCC 12's false "potential null pointer dereference" inside CLI11 (see tools/motion-sim).
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
