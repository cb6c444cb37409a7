# What several tools share.
add_library(motion_stop_signals STATIC stop_signals.cpp)
target_link_libraries(motion_stop_signals PRIVATE motion_warnings)
target_include_directories(motion_stop_signals PUBLIC ${PROJECT_SOURCE_DIR})
