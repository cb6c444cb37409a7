motion_library(NAME motion_daemon DEPS motion_rt motion_control motion_control_io motion_drivers motion_config motion_dds spdlog::spdlog nlohmann_json::nlohmann_json)

find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
target_link_libraries(motion_daemon PUBLIC PkgConfig::LIBSYSTEMD)

add_executable(motiond service/main.cpp)
target_link_libraries(motiond PRIVATE motion_daemon CLI11::CLI11 motion_warnings)
