# One folder per benchmark binary (bench/<name>/CMakeLists.txt); bench/support holds what
# they share.
add_subdirectory(classroom)
add_subdirectory(kinematics)
add_subdirectory(lab)
add_subdirectory(link)
add_subdirectory(replay)
add_subdirectory(robot_view)
add_subdirectory(sim)
add_subdirectory(startup)
