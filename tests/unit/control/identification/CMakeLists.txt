# Identification of dynamic parameters: regressor, base parameters, excitation, estimation,
# consistency and the URDF round trip, in one executable.
file(GLOB identification_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
motion_test(identification_test LABELS unit
  SOURCES ${identification_test_sources}
  LIBS motion_identification motion_control_io)
target_compile_definitions(identification_test PRIVATE MOTION_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")
