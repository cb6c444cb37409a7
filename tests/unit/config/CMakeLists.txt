motion_test(config_service_keys_test LABELS unit
  SOURCES service_keys_test.cpp
  LIBS motion_config)
