motion_library(NAME motion_rt DEPS Threads::Threads)
