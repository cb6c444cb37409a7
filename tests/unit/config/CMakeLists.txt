motion_test(config_test LABELS unit
  SOURCES test_default.cpp test_errors.cpp test_ranges.cpp test_cross_checks.cpp
          test_files.cpp test_hash.cpp test_suggest.cpp test_yaml_reader.cpp test_corpus.cpp
          test_examples.cpp
  LIBS motion_config)
target_compile_definitions(config_test PRIVATE
  MOTION_CONFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}/config"
  MOTION_CONFIG_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  MOTION_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/config_loader")

motion_test(config_service_keys_test LABELS unit
  SOURCES service_keys_test.cpp
  LIBS motion_config)
