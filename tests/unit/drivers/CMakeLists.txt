motion_test(sim_bus_test LABELS unit
  SOURCES sim_bus_test.cpp
  LIBS motion_drivers)

motion_test(cia402_test LABELS unit
  SOURCES cia402_state_machine_test.cpp cia402_mode_scaling_test.cpp
  LIBS motion_drivers)
motion_test(canopen_test LABELS unit
  SOURCES canopen_sdo_test.cpp canopen_pdo_test.cpp canopen_messages_test.cpp
          canopen_bus_load_test.cpp canopen_clock_sync_test.cpp
  LIBS motion_drivers)
motion_test(canopen_bus_test LABELS unit
  SOURCES canopen_bus_test.cpp
  LIBS motion_drivers motion_alloc_trap)
motion_test(canopen_closed_loop_test LABELS unit
  SOURCES canopen_closed_loop_test.cpp
  LIBS motion_drive_sim_node)

option(MOTION_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(MOTION_BUILD_FUZZERS)
  # The decoders are compiled into the target so that libFuzzer's coverage instrumentation sees them.
  set(co ${PROJECT_SOURCE_DIR}/drivers/canopen)
  add_executable(canopen_decoders_fuzz canopen_decoders_fuzz.cpp ${co}/can_error.cpp ${co}/emcy.cpp ${co}/nmt.cpp
    ${co}/pdo_mapping.cpp ${co}/sdo_abort.cpp ${co}/sdo_client.cpp ${co}/sdo_server.cpp)
  target_include_directories(canopen_decoders_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(canopen_decoders_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(canopen_decoders_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(canopen_decoders_fuzz PRIVATE motion_warnings)
endif()
