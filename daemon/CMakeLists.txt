# The daemon in three libraries, by where the code runs:
#   cycle/    motion_cycle     the RT cycle: rt, control and drivers only (no logging, DDS,
#                              YAML or config: tests/unit/daemon/cycle_includes_check.sh holds it to that)
#   assembly/ motion_assembly  config → the cycle's objects (plants, laws, buses, groups)
#   service/  motion_service   the non-RT side and motiond's main
add_subdirectory(cycle)
add_subdirectory(assembly)
add_subdirectory(service)

# The whole daemon, for tests and tools that drive it end to end.
add_library(motion_daemon INTERFACE)
target_link_libraries(motion_daemon INTERFACE motion_service motion_assembly motion_cycle)
