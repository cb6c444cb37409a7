motion_library(NAME motion_config DEPS yaml-cpp)
