# deltalab::core — pure C++17 + Eigen, no Qt: geometry, kinematics, workspace, trajectories,
# point lists, the program language.
find_package(Threads REQUIRED)

add_library(deltalab_core
    cartesian_path.cpp
    cell_scene.cpp
    command_line.cpp
    delta_geometry.cpp
    delta_kinematics.cpp
    dry_run_port.cpp
    joint_move.cpp
    orbit_camera.cpp
    point_csv.cpp
    point_list.cpp
    program_robot_port.cpp
    program_runner.cpp
    register_table.cpp
    replay_engine.cpp
    robot_parameters.cpp
    robot_scene.cpp
    text_file.cpp
    tp_checker.cpp
    tp_language.cpp
    tp_lexer.cpp
    tp_parse_expression.cpp
    tp_parse_instructions.cpp
    tp_parse_position.cpp
    tp_parser.cpp
    tp_printer.cpp
    tp_syntax.cpp
    tp_unsupported.cpp
    workspace.cpp)
add_library(deltalab::core ALIAS deltalab_core)
deltalab_public_headers(deltalab_core core)
target_compile_features(deltalab_core PUBLIC cxx_std_17)
target_link_libraries(deltalab_core
    PUBLIC Eigen3::Eigen Threads::Threads
    PRIVATE deltalab::warnings)
