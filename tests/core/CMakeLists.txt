# deltalab_core_tests, linked against deltalab::core only.
add_executable(deltalab_core_tests
    test_cartesian_path.cpp
    test_command_line.cpp
    test_enum_names.cpp
    test_examples.cpp
    test_geometry.cpp
    test_joint_move.cpp
    test_kinematics.cpp
    test_point_csv.cpp
    test_point_list.cpp
    test_program_runner_io.cpp
    test_register_table.cpp
    test_replay_engine.cpp
    test_robot_scene.cpp
    test_tp_checker.cpp
    test_tp_corpus.cpp
    test_tp_limits.cpp
    test_tp_parser.cpp
    test_tp_runner.cpp
    test_workspace.cpp)
target_link_libraries(deltalab_core_tests PRIVATE deltalab::core deltalab::warnings GTest::gtest_main)
target_compile_definitions(deltalab_core_tests PRIVATE
    DELTALAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    DELTALAB_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
gtest_discover_tests(deltalab_core_tests DISCOVERY_TIMEOUT 60)
