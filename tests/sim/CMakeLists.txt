# tests/sim mirrors src/sim.
#   deltalab_sim_model_tests   the Qt-free model, register map and protocol engine
#   deltalab_sim_server_tests  the Qt server, config and CLI, and peers nobody here wrote
#                              (mbpoll, libmodbus, pymodbus) — all on 127.0.0.1 only
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBMODBUS REQUIRED IMPORTED_TARGET libmodbus)
find_package(Qt6 REQUIRED COMPONENTS Test)
find_program(DELTALAB_MBPOLL mbpoll)
set(DELTALAB_PYTHON3 /usr/bin/python3)

add_executable(deltalab_sim_model_tests
    test_robot_model.cpp
    test_robot_motors.cpp
    test_cell.cpp
    test_modbus_protocol.cpp
    test_robot_registers.cpp)
target_link_libraries(deltalab_sim_model_tests
    PRIVATE deltalab::sim_model deltalab::warnings GTest::gtest_main)
gtest_discover_tests(deltalab_sim_model_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sim)

add_executable(deltalab_sim_server_tests
    sim_test_main.cpp
    server_fixture.cpp
    test_sim_config.cpp
    test_sim_server.cpp
    test_sim_instructor.cpp
    test_sim_peers.cpp
    test_sim_memory.cpp
    test_lab_server.cpp
    test_deltasim_program.cpp)
target_link_libraries(deltalab_sim_server_tests
    PRIVATE deltalab::sim deltalab::sim_app deltalab::test_support deltalab::warnings Qt6::Test
            PkgConfig::LIBMODBUS GTest::gtest)
target_compile_definitions(deltalab_sim_server_tests PRIVATE
    DELTALAB_DELTASIM_PATH="$<TARGET_FILE:deltasim>"
    DELTALAB_MBPOLL_PATH="${DELTALAB_MBPOLL}"
    DELTALAB_PYTHON3_PATH="${DELTALAB_PYTHON3}"
    DELTALAB_PYMODBUS_PEER="${CMAKE_CURRENT_SOURCE_DIR}/pymodbus_peer.py"
    DELTALAB_PYMODBUS_OBSERVER_PEER="${CMAKE_CURRENT_SOURCE_DIR}/pymodbus_observer_peer.py"
    DELTALAB_PYMODBUS_INSTRUCTOR_PEER="${CMAKE_CURRENT_SOURCE_DIR}/pymodbus_instructor_peer.py")
add_dependencies(deltalab_sim_server_tests deltasim)
gtest_discover_tests(deltalab_sim_server_tests DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 60 LABELS sim)

# Soak: 30 libmodbus clients at 100 Hz on one deltasim process while deltactl
# replays points; ~20 s. Its own label, so `ctest -L soak` runs it alone and `-LE soak` skips
# it. DELTALAB_SOAK_SECONDS / _CLIENTS / _RATE_HZ in the environment change its size.
if(TARGET deltactl)
    add_executable(deltalab_sim_soak_tests sim_test_main.cpp test_soak.cpp)
    target_link_libraries(deltalab_sim_soak_tests
        PRIVATE deltalab::core deltalab::test_support deltalab::warnings Qt6::Core
                PkgConfig::LIBMODBUS GTest::gtest)
    target_compile_definitions(deltalab_sim_soak_tests PRIVATE
        DELTALAB_DELTASIM_PATH="$<TARGET_FILE:deltasim>"
        DELTALAB_DELTACTL_PATH="$<TARGET_FILE:deltactl>")
    add_dependencies(deltalab_sim_soak_tests deltasim deltactl)
    add_test(NAME SimSoak.ThirtyClientsAt100HzWhileReplaying COMMAND deltalab_sim_soak_tests)
    set_tests_properties(SimSoak.ThirtyClientsAt100HzWhileReplaying PROPERTIES
        LABELS soak TIMEOUT 300)
endif()
