motion_library(NAME motion_config DEPS yaml-cpp)

# The embedded default: motiond.yaml becomes a raw string literal in a generated source, so the
# binary carries the file byte for byte. Editing the YAML re-runs this at the next build.
set(motion_default_yaml ${CMAKE_CURRENT_SOURCE_DIR}/motiond.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${motion_default_yaml})
file(READ ${motion_default_yaml} MOTION_DEFAULT_YAML)
set(MOTION_RAW_DELIMITER "motiond_yaml")
string(FIND "${MOTION_DEFAULT_YAML}" ")${MOTION_RAW_DELIMITER}\"" motion_delimiter_at)
if(NOT motion_delimiter_at EQUAL -1)
  message(FATAL_ERROR "motiond.yaml contains the raw-string delimiter )${MOTION_RAW_DELIMITER}\"")
endif()
configure_file(embedded_default.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_default.cpp @ONLY)
target_sources(motion_config PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/embedded_default.cpp)
target_link_libraries(motion_config PRIVATE motion_warnings)
