# deltactl: its commands as a library (unit tests) and the real binary end to end.
set(DELTALAB_CLI_TESTS
    test_cli_options.cpp
    test_kinematics_commands.cpp)
# The link commands are driven end to end against the deltasim program, when it is built.
if(TARGET deltasim)
    list(APPEND DELTALAB_CLI_TESTS
        test_cli_inputs.cpp
        test_link_commands.cpp
        test_run_command.cpp
        test_stop_command.cpp
        test_wire_order.cpp)
endif()
add_executable(deltalab_cli_tests ${DELTALAB_CLI_TESTS})
# The Qt-aware main: the end-to-end tests wait for processes with an event loop.
target_link_libraries(deltalab_cli_tests PRIVATE deltalab::cli_commands deltalab::test_support
    deltalab_qt_test_main Qt6::Test GTest::gtest deltalab::warnings)
if(TARGET deltasim)
    target_compile_definitions(deltalab_cli_tests PRIVATE
        DELTASIM_BINARY="$<TARGET_FILE:deltasim>" DELTACTL_BINARY="$<TARGET_FILE:deltactl>"
        DELTALAB_PROGRAMS_DIR="${PROJECT_SOURCE_DIR}/resources/programs")
    add_dependencies(deltalab_cli_tests deltasim deltactl)
endif()
gtest_discover_tests(deltalab_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# The fault campaign for deltactl replay: the binary through a fault-injecting proxy
# in front of deltasim. ctest -L fault runs it with the link's.
if(TARGET deltasim)
    add_executable(deltalab_cli_fault_tests test_replay_faults.cpp)
    target_link_libraries(deltalab_cli_fault_tests PRIVATE deltalab::core deltalab::test_support
        deltalab_qt_test_main Qt6::Test GTest::gtest deltalab::warnings)
    target_compile_definitions(deltalab_cli_fault_tests PRIVATE
        DELTASIM_BINARY="$<TARGET_FILE:deltasim>" DELTACTL_BINARY="$<TARGET_FILE:deltactl>")
    add_dependencies(deltalab_cli_fault_tests deltasim deltactl)
    gtest_discover_tests(deltalab_cli_fault_tests DISCOVERY_TIMEOUT 60
        PROPERTIES TIMEOUT 150 LABELS fault)
endif()

# The binary as a user types it (docs/design.md §8): values, exit codes, messages.
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh)
function(deltactl_e2e name code regex)
    add_test(NAME Deltactl.${name} COMMAND ${_expect} ${code} ${regex} $<TARGET_FILE:deltactl> ${ARGN})
endfunction()
deltactl_e2e(FkAsTyped 0 "^87\\.727 9\\.232 -156\\.287$" fk 38 -19 64)
deltactl_e2e(IkAsTyped 0 "^15\\.052 49\\.313 49\\.313$" ik 0 -50 -200)
deltactl_e2e(IkUnreachableExits2 2 "^error: unreachable: .*arm 1" ik 0 0 -400)
deltactl_e2e(IkJointLimitExits2 2 "^error: joint 1 at 90\\.083 deg" ik 80 40 -280)
deltactl_e2e(WorkspaceJson 0 "\"volume_mm3\": [0-9]+" workspace --json)
# A huge robot used to abort on std::bad_alloc: the cell count is bounded (exit 2).
deltactl_e2e(WorkspaceHugeRobotExits2 2 "more than the limit of 20000000 cells. use --cell [0-9.]+ or more"
    workspace --geometry 1000000,1000000,1000000,1000000)
deltactl_e2e(UnknownCommandExits2 2 "unknown command 'jog'" jog)
deltactl_e2e(HelpExits0 0 "deltactl fk|fk A1 A2 A3" --help)
# deltactl check: the shipped example programs are clean; problems are FILE:LINE:COL.
set(_programs ${PROJECT_SOURCE_DIR}/resources/programs)
deltactl_e2e(CheckThesisExampleOk 0 "thesis_example\\.ls: ok$"
    check ${_programs}/thesis_example.ls --points ${_programs}/thesis_points.csv)
deltactl_e2e(CheckSquareOk 0 "square\\.ls: ok$" check ${_programs}/square.ls)
deltactl_e2e(CheckPickAndPlaceOk 0 "pick_and_place\\.ls: ok$" check ${_programs}/pick_and_place.ls)
deltactl_e2e(CheckCounterLoopOk 0 "counter_loop\\.ls: ok$" check ${_programs}/counter_loop.ls)
deltactl_e2e(CheckConveyorOk 0 "conveyor\\.ls: ok$" check ${_programs}/conveyor.ls)
deltactl_e2e(CheckThesisWithoutPointsExits2 2
    "thesis_example\\.ls:4:6: P\\[1\\] is not taught" check ${_programs}/thesis_example.ls)
deltactl_e2e(CheckWrongSpeedUnitExits2 2
    "tp_broken\\.ls:2:11: J speed must be in %, not mm/sec"
    check ${CMAKE_CURRENT_SOURCE_DIR}/data/tp_broken.ls)
deltactl_e2e(CheckCntAbove100Exits2 2 "tp_broken\\.ls:3:21: CNT120 is outside 0\\.\\.100"
    check ${CMAKE_CURRENT_SOURCE_DIR}/data/tp_broken.ls)
deltactl_e2e(CheckUnknownLabelExits2 2 "tp_broken\\.ls:4:12: unknown label LBL\\[7\\]"
    check ${CMAKE_CURRENT_SOURCE_DIR}/data/tp_broken.ls)
deltactl_e2e(CheckUnknownCallExits2 2 "tp_broken\\.ls:5:9: unknown program 'NOWHERE'"
    check ${CMAKE_CURRENT_SOURCE_DIR}/data/tp_broken.ls)
deltactl_e2e(CheckMissingFileExits2 2 "^error: cannot read" check /nonexistent/x.ls)
# deltactl run checks first: a problem exits 2 before any connection (port 1: nobody there).
deltactl_e2e(RunChecksFirstExits2 2 "tp_broken\\.ls:2:11: J speed must be in %, not mm/sec"
    run ${CMAKE_CURRENT_SOURCE_DIR}/data/tp_broken.ls --host 127.0.0.1 --port 1)
deltactl_e2e(RunWithoutRobotExits3 3 "^error: no connection within"
    run ${_programs}/square.ls --host 127.0.0.1 --port 1 --timeout 1)
