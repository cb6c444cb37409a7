motion_library(NAME motion_control DEPS Eigen3::Eigen)

# Model loaders (URDF, YAML) are set-up code with their own parsers: a separate library, so
# the RT library and its users depend on Eigen alone.
get_target_property(motion_control_sources motion_control SOURCES)
list(FILTER motion_control_sources EXCLUDE REGEX "/control/(io|identification)/")
set_target_properties(motion_control PROPERTIES SOURCES "${motion_control_sources}")

find_package(urdfdom REQUIRED)
file(GLOB motion_control_io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(motion_control_io STATIC ${motion_control_io_sources})
target_include_directories(motion_control_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(motion_control_io PUBLIC motion_control PRIVATE yaml-cpp ${urdfdom_LIBRARIES} motion_warnings)
target_include_directories(motion_control_io SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})

# Identification of dynamic parameters (regressor, base parameters, excitation, estimation):
# offline code that allocates freely, so it stays out of the RT library.
file(GLOB motion_identification_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/identification/*.cpp)
add_library(motion_identification STATIC ${motion_identification_sources})
target_include_directories(motion_identification PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(motion_identification PUBLIC motion_control PRIVATE motion_warnings)
