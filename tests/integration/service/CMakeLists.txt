# The service as systemd sees it: unit verification, sd_notify protocol, packaging.
add_test(NAME systemd_unit_verify
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/verify_unit.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:motiond>)
set_tests_properties(systemd_unit_verify PROPERTIES LABELS integration SKIP_RETURN_CODE 77)

motion_test(sd_notify_test LABELS integration
  SOURCES sd_notify_test.cpp
  LIBS motion_config)
target_compile_definitions(sd_notify_test PRIVATE MOTIOND_PATH="$<TARGET_FILE:motiond>")
add_dependencies(sd_notify_test motiond)
