# GUI tests: the real widgets driven with QTest on the offscreen platform (the test main sets
# QT_QPA_PLATFORM=offscreen when no display is set), against the embedded virtual robot.
add_executable(deltalab_app_tests
    test_classroom_window.cpp
    test_communication_window.cpp
    test_control_window.cpp
    test_dimensions_window.cpp
    test_help_menu.cpp
    test_hold.cpp
    test_io_window.cpp
    test_layout.cpp
    test_main_window.cpp
    test_monitor_window.cpp
    test_motion_owner.cpp
    test_observer_pendant.cpp
    test_position_window.cpp
    test_programming_window.cpp
    test_restart.cpp
    test_robot_view.cpp
    test_status_line.cpp
    test_tooltips.cpp
    test_traffic_log_window.cpp
    test_virtual_robot_window.cpp
    test_window_registry.cpp
    test_work_cell.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_test_main.cpp)
target_compile_definitions(deltalab_app_tests PRIVATE DELTALAB_TEST_WIDGETS
    DELTALAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    DELTASIM_BINARY="$<TARGET_FILE:deltasim>")
target_link_libraries(deltalab_app_tests PRIVATE deltalab::app deltalab::test_support
    Qt6::Test GTest::gtest deltalab::warnings)
gtest_discover_tests(deltalab_app_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120
    ENVIRONMENT QT_QPA_PLATFORM=offscreen)
# The tests start these programs.
add_dependencies(deltalab_app_tests deltasim)

# The Help menu tests: a file-manager stand-in (a QObject slot, so moc), the checkout the build
# tree falls back to, and a course's German translation made with lrelease.
set_target_properties(deltalab_app_tests PROPERTIES AUTOMOC ON)
set(_test_translations ${CMAKE_CURRENT_BINARY_DIR}/translations)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/data/deltalab_de.ts
    PROPERTIES OUTPUT_LOCATION ${_test_translations})
qt_add_lrelease(deltalab_app_tests TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/data/deltalab_de.ts
    NO_GLOBAL_TARGET)
target_compile_definitions(deltalab_app_tests PRIVATE
    DELTALAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DELTALAB_EXPECTED_VERSION="${PROJECT_VERSION}"
    DELTALAB_TEST_TRANSLATIONS_DIR="${_test_translations}")
add_dependencies(deltalab_app_tests deltalab_lrelease) # the build tree's deltalab_en.qm
