# motion-sim: offline studies and comparisons, one subcommand per file (*_command.cpp).
file(GLOB motion_sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(motion-sim ${motion_sim_sources})
target_link_libraries(motion-sim PRIVATE motion_control motion_control_io CLI11::CLI11 motion_warnings)
# The studies read their robot files from the source tree's config/robots unless told otherwise.
target_compile_definitions(motion-sim PRIVATE MOTION_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")
# GCC 12 reports a false "potential null pointer dereference" inside CLI11's detail::split()
# (std::string relocation in vector growth); it is not in our code.
set_source_files_properties(${motion_sim_sources} PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
