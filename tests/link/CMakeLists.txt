# deltalab::link against independent peers (pymodbus) and broken servers, on 127.0.0.1.
add_executable(deltalab_link_tests
    test_link_trust.cpp
    test_original_block.cpp
    test_pace.cpp
    test_replay_driver.cpp
    test_robot_link.cpp
    test_robot_link_read_registers.cpp
    test_robot_link_write_registers.cpp)
target_link_libraries(deltalab_link_tests PRIVATE deltalab::link deltalab::test_support
    deltalab_qt_test_main Qt6::Test GTest::gtest deltalab::warnings)
gtest_discover_tests(deltalab_link_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# deltalab::link against DeltaLab's own virtual robot: embedded, and the deltasim program.
# Only when the sim module is part of the build (DELTALAB_MODULES).
if(TARGET deltalab::sim AND TARGET deltasim)
    add_executable(deltalab_link_deltasim_tests test_link_deltasim.cpp test_program_driver.cpp
        test_wire_order.cpp)
    target_link_libraries(deltalab_link_deltasim_tests PRIVATE deltalab::link deltalab::sim
        deltalab::test_support deltalab_qt_test_main Qt6::Test GTest::gtest deltalab::warnings)
    target_compile_definitions(deltalab_link_deltasim_tests PRIVATE
        DELTASIM_BINARY="$<TARGET_FILE:deltasim>")
    add_dependencies(deltalab_link_deltasim_tests deltasim)
    gtest_discover_tests(deltalab_link_deltasim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

    # The fault campaign: the link through a fault-injecting proxy in front of
    # deltasim. ctest -L fault runs it with the deltactl one.
    add_executable(deltalab_link_fault_tests test_fault_campaign.cpp)
    target_link_libraries(deltalab_link_fault_tests PRIVATE deltalab::link
        deltalab::test_support deltalab_qt_test_main Qt6::Test GTest::gtest deltalab::warnings)
    target_compile_definitions(deltalab_link_fault_tests PRIVATE
        DELTASIM_BINARY="$<TARGET_FILE:deltasim>")
    add_dependencies(deltalab_link_fault_tests deltasim)
    gtest_discover_tests(deltalab_link_fault_tests DISCOVERY_TIMEOUT 60
        PROPERTIES TIMEOUT 120 LABELS fault)
endif()
