# The service as systemd sees it: unit verification, sd_notify protocol, packaging.
add_test(NAME systemd_unit_verify
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/verify_unit.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:motiond>)
set_tests_properties(systemd_unit_verify PROPERTIES LABELS integration SKIP_RETURN_CODE 77)

motion_test(sd_notify_test LABELS integration
  SOURCES sd_notify_test.cpp
  LIBS motion_config)
target_compile_definitions(sd_notify_test PRIVATE MOTIOND_PATH="$<TARGET_FILE:motiond>")
add_dependencies(sd_notify_test motiond)

# The package is made from the plain build; a sanitized one builds only the suites.
if(NOT MOTION_SANITIZED)
  add_test(NAME deb_package
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(deb_package PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

motion_test(fault_matrix_test LABELS integration
  SOURCES fault_matrix_test.cpp
  LIBS motion_daemon)

motion_test(service_cli_test LABELS integration
  SOURCES service_cli_test.cpp
  LIBS motion_config)
target_compile_definitions(service_cli_test PRIVATE MOTIOND_PATH="$<TARGET_FILE:motiond>")
add_dependencies(service_cli_test motiond)
