# deltactl: the command-line tool. The commands live in a library so that tests call them.
add_library(deltalab_cli_commands
    cli_args.cpp
    robot_options.cpp
    kinematics_commands.cpp
    link_options.cpp
    point_file.cpp
    link_commands.cpp
    program_commands.cpp)
add_library(deltalab::cli_commands ALIAS deltalab_cli_commands)
target_include_directories(deltalab_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deltalab_cli_commands PUBLIC deltalab::core deltalab::link
    PRIVATE deltalab::warnings)

add_executable(deltactl main.cpp)
target_link_libraries(deltactl PRIVATE deltalab::cli_commands deltalab::warnings)

# --- installed (cmake/DeltaLabInstallLayout.cmake) ------------------------------------------
target_link_libraries(deltactl PRIVATE deltalab::version)
install(TARGETS deltactl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
