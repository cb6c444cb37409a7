motion_library(NAME motion_drivers DEPS motion_rt motion_control)
