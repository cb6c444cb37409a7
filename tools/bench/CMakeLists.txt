# The EtherCAT master's cycle alone, for tools/bench/ecat_jitter_vs_cyclictest.sh.
add_executable(motion-ecat-cycle ecat_cycle.cpp)
target_link_libraries(motion-ecat-cycle PRIVATE motion_drivers CLI11::CLI11 Threads::Threads motion_warnings)
set_source_files_properties(ecat_cycle.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

if(NOT MOTION_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)

add_executable(motion-bench main.cpp dynamics_bench.cpp control_cycle_bench.cpp kdl_chain.cpp delta_bench.cpp delta3_reference.cpp hexa_minpack_fk.cpp)
target_link_libraries(motion-bench PRIVATE motion_control motion_control_io benchmark::benchmark
  ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES} motion_warnings)
target_include_directories(motion-bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(motion-bench PRIVATE MOTION_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")
