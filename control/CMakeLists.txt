motion_library(NAME motion_control DEPS Eigen3::Eigen)
