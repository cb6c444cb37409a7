# libFuzzer targets (clang only, MOTION_FUZZ=ON). Every library is built with
# -fsanitize=fuzzer-no-link plus ASan/UBSan (cmake/fuzzing.cmake); each target links the fuzzer
# runtime. Run: build-fuzz/bin/<target> -max_total_time=60 tests/fuzz/corpus/<name>.
function(motion_fuzz_target name)
  cmake_parse_arguments(MF "" "" "LIBS;SOURCES" ${ARGN})
  add_executable(${name}_fuzz ${name}_fuzz.cpp ${MF_SOURCES})
  target_link_libraries(${name}_fuzz PRIVATE ${MF_LIBS} motion_warnings)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
endfunction()

motion_fuzz_target(config_loader LIBS motion_config)
motion_fuzz_target(cia402 LIBS motion_drivers)
motion_fuzz_target(canopen LIBS motion_drivers)
motion_fuzz_target(ethercat LIBS motion_ecat_sim_segment)
# Command validation alone, without the Fast DDS library around it.
motion_fuzz_target(dds_command LIBS motion_rt
  SOURCES ${PROJECT_SOURCE_DIR}/dds/command_validation.cpp ${PROJECT_SOURCE_DIR}/dds/names.cpp)
