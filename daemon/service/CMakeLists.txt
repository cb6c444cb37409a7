find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

motion_library(NAME motion_service DEPS motion_assembly motion_cycle motion_config motion_dds motion_identification
  motion_control_io spdlog::spdlog
  nlohmann_json::nlohmann_json PkgConfig::LIBSYSTEMD)

add_executable(motiond main.cpp)
target_link_libraries(motiond PRIVATE motion_service CLI11::CLI11 motion_warnings)
