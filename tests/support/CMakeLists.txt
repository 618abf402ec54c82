# Shared test helpers: child processes on 127.0.0.1, free ports, and a Qt-aware gtest main.
set(CMAKE_AUTOMOC ON)
add_library(deltalab_test_support STATIC peer_process.cpp peer_process.h fault_proxy.cpp
    fault_proxy.h)
add_library(deltalab::test_support ALIAS deltalab_test_support)
target_include_directories(deltalab_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deltalab_test_support PUBLIC Qt6::Core Qt6::Network PRIVATE deltalab::warnings)
target_compile_definitions(deltalab_test_support PRIVATE
    DELTALAB_ROBOT_PEER_SCRIPT="${PROJECT_SOURCE_DIR}/tests/link/peers/robot_peer.py")

# Object library so each test binary gets the main compiled for its own needs (core Qt or widgets).
add_library(deltalab_qt_test_main OBJECT qt_test_main.cpp)
target_link_libraries(deltalab_qt_test_main PUBLIC Qt6::Core GTest::gtest)
