motion_library(NAME motion_daemon DEPS motion_rt motion_control motion_drivers motion_config spdlog::spdlog nlohmann_json::nlohmann_json)

add_executable(motiond main.cpp)
target_link_libraries(motiond PRIVATE motion_daemon CLI11::CLI11 motion_warnings)
