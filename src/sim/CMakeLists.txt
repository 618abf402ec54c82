# The virtual robot (docs/design.md §5), in three layers:
#   deltalab::sim_model  pure C++17, no Qt: the robot's physics, its register map and the
#                        Modbus TCP protocol engine (bytes in → bytes out; unit-tested, fuzzable)
#   deltalab::sim        Qt Core + Network: the TCP transport, real-time clock, config file,
#                        fault injection — VirtualRobotServer, embeddable by the GUI, and
#                        LabServer, a lab's robots over worker threads
#   deltasim             the program (docs/design.md §8)
add_library(deltalab_sim_model
    cell.cpp
    scene_presets.cpp
    robot_model.cpp
    robot_registers.cpp
    modbus_protocol.cpp)
add_library(deltalab::sim_model ALIAS deltalab_sim_model)
deltalab_public_headers(deltalab_sim_model sim)
target_compile_features(deltalab_sim_model PUBLIC cxx_std_17)
target_link_libraries(deltalab_sim_model PUBLIC deltalab::core PRIVATE deltalab::warnings)

add_library(deltalab_sim
    sim_config.cpp
    virtual_robot_server.cpp
    lab_server.cpp
    ${PROJECT_SOURCE_DIR}/include/deltalab/sim/virtual_robot_server.h)
add_library(deltalab::sim ALIAS deltalab_sim)
set_target_properties(deltalab_sim PROPERTIES AUTOMOC ON)
target_link_libraries(deltalab_sim
    PUBLIC deltalab::sim_model Qt6::Core Qt6::Network
    PRIVATE deltalab::warnings)

# The command line lives in a library so that tests parse arguments without a process.
add_library(deltalab_sim_app app/sim_options.cpp app/lab_setup.cpp)
add_library(deltalab::sim_app ALIAS deltalab_sim_app)
target_include_directories(deltalab_sim_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/app)
target_link_libraries(deltalab_sim_app PUBLIC deltalab::sim PRIVATE deltalab::warnings)

add_executable(deltasim app/main.cpp)
target_link_libraries(deltasim PRIVATE deltalab::sim_app deltalab::warnings)

# --- installed (cmake/DeltaLabInstallLayout.cmake) ------------------------------------------
target_link_libraries(deltasim PRIVATE deltalab::version)
install(TARGETS deltasim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
