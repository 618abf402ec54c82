# deltalab::link — the Modbus TCP client (QModbusTcpClient in a worker thread).
set(CMAKE_AUTOMOC ON)
# Headers with a Q_OBJECT are listed so that AUTOMOC sees them.
add_library(deltalab_link
    lab_watch.cpp
    motion_control.cpp
    program_driver.cpp
    replay_driver.cpp
    robot_link.cpp
    robot_link_worker.cpp
    robot_link_worker.h)
add_library(deltalab::link ALIAS deltalab_link)
deltalab_public_headers(deltalab_link link
    lab_watch.h link_types.h motion_control.h program_driver.h replay_driver.h robot_link.h)
target_include_directories(deltalab_link
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deltalab_link
    PUBLIC deltalab::core Qt6::Core Qt6::Network Qt6::SerialBus
    PRIVATE deltalab::warnings)
