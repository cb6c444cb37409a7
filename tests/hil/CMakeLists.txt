# vcan hardware-in-loop tests: the binary runs inside user-mode Linux (run_hil.sh), never on the
# host (which has no CAN), so its tests are not discovered into ctest directly. One ctest test
# boots the VM and runs them all; one ctest test per scenario reads its verdict from its XML;
# hil.vm_finished fails when the VM did not finish in time.
add_executable(hil_test hil_test.cpp hil_motiond_test.cpp hil_support.cpp)
target_link_libraries(hil_test PRIVATE motion_drivers motion_rt GTest::gtest GTest::gtest_main Threads::Threads
  nlohmann_json::nlohmann_json motion_warnings)
add_dependencies(hil_test motion-drive-sim motiond)

set(hil_out ${CMAKE_BINARY_DIR}/hil)
add_test(NAME hil.vm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_hil.sh $<TARGET_FILE:hil_test> ${hil_out} 300 * --fixture)
# RUN_SERIAL: the VM has one CPU's worth of time to share; nothing else runs beside it.
set_tests_properties(hil.vm PROPERTIES LABELS hil TIMEOUT 330 FIXTURES_SETUP hil_vm RUN_SERIAL TRUE)
# Scenarios with the test master (Hil) and with motiond itself (HilDaemon).
foreach(scenario
    Hil.BootOfThreeNodes Hil.EnableAll Hil.CspTrackingAt1kHz Hil.CstComputedTorqueTracking Hil.QuickStopAndDisable
    Hil.Row1DriveFaultWithEmcy Hil.Row2FaultBitWithoutEmcy Hil.Row3HeartbeatLost Hil.Row4NodeNeverBoots
    Hil.Row5FeedbackStale Hil.Row6ShortLongAndGarbageFrames Hil.Row7ErrorPassiveAndBusOff
    Hil.DcSyncEstimateConverges Hil.CansendByHandGetsTheDeviceType
    HilDaemon.MotiondCspProgramOnCan HilDaemon.MotiondCstComputedTorqueOnCan HilDaemon.Row4MotiondNodeNeverBoots
    HilDaemon.Row8MotiondKilledDrivesStopOnTheirOwn HilDaemon.Row18RealtimeStepsDoNotMoveTheCadence)
  add_test(NAME hil.${scenario}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_result.sh ${hil_out} ${scenario})
  set_tests_properties(hil.${scenario} PROPERTIES LABELS hil FIXTURES_REQUIRED hil_vm)
endforeach()
add_test(NAME hil.vm_finished COMMAND grep -qx finished ${hil_out}/vm_status)
set_tests_properties(hil.vm_finished PROPERTIES LABELS hil FIXTURES_REQUIRED hil_vm)
