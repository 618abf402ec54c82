# deltalab::app — the pendant GUI (Qt Widgets, .ui forms in ui/, resources in resources/),
# and the deltalab program. Every form in ui/ belongs to it.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Svg SvgWidgets Charts)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTOUIC ON)
set(CMAKE_AUTORCC ON)
set(CMAKE_AUTOUIC_SEARCH_PATHS ${PROJECT_SOURCE_DIR}/ui)

set(DELTALAB_APP_SOURCES
    cell_monitor.cpp
    cell_panel.cpp
    cell_report.cpp
    classroom_roster.cpp
    classroom_tile.cpp
    classroom_window.cpp
    code_editor.cpp
    communication_window.cpp
    control_window.cpp
    data_locations.cpp
    dimensions_window.cpp
    io_lamp.cpp
    io_window.cpp
    main_window.cpp
    monitor_window.cpp
    point_table_model.cpp
    position_window.cpp
    programming_window.cpp
    robot_choice.cpp
    robot_session.cpp
    robot_status_panel.cpp
    robot_view.cpp
    robot_view_window.cpp
    status_line.cpp
    tp_highlighter.cpp
    traffic_entry_ring.cpp
    traffic_log_filter.cpp
    traffic_log_model.cpp
    traffic_log_window.cpp
    translations.cpp
    user_guide_window.cpp
    virtual_robot_window.cpp
    window_registry.cpp
    background_task.h
    changed.h
    form.h
    register_link.h)
# Forms are found through AUTOUIC_SEARCH_PATHS from each `#include "ui_<form>.h"`; listing them
# as sources as well would make two rules for the same header.
add_library(deltalab_app ${DELTALAB_APP_SOURCES} ${PROJECT_SOURCE_DIR}/resources/deltalab.qrc)
add_library(deltalab::app ALIAS deltalab_app)
deltalab_public_headers(deltalab_app app
    app_settings.h cell_monitor.h cell_panel.h cell_report.h classroom_roster.h
    classroom_tile.h classroom_window.h code_editor.h communication_window.h control_window.h
    data_locations.h
    dimensions_window.h file_dialogs.h io_lamp.h io_window.h main_window.h monitor_window.h
    point_table_model.h position_window.h programming_window.h robot_choice.h robot_session.h
    robot_status_panel.h robot_view.h robot_view_window.h status_line.h tp_highlighter.h traffic_entry_ring.h
    traffic_log_filter.h traffic_log_model.h traffic_log_window.h translations.h
    user_guide_window.h virtual_robot_window.h window_registry.h)
target_include_directories(deltalab_app
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deltalab_app
    PUBLIC deltalab::core deltalab::link deltalab::sim Qt6::Widgets Qt6::Svg Qt6::SvgWidgets
        Qt6::Charts
    PRIVATE deltalab::warnings)

add_executable(deltalab main.cpp)
target_link_libraries(deltalab PRIVATE deltalab::app deltalab::warnings)

# --- installed: the program, its version and data folders, its translations ----------------
# (layout: cmake/DeltaLabInstallLayout.cmake; data_locations.cpp reads <deltalab/install_dirs.h>)
target_link_libraries(deltalab_app PRIVATE deltalab::version)
target_link_libraries(deltalab PRIVATE deltalab::version)
install(TARGETS deltalab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# translations/deltalab_en.ts is the English source a course translates (translations/README.md);
# `cmake --build build --target update_translations` refreshes it from the sources and forms.
find_package(Qt6 6.4 REQUIRED COMPONENTS LinguistTools)
set(DELTALAB_APP_FORMS
    cell_panel.ui classroom_window.ui communication_window.ui control_window.ui
    dimensions_window.ui io_window.ui main_window.ui monitor_window.ui position_window.ui
    programming_window.ui robot_status_panel.ui robot_view_window.ui traffic_log_window.ui
    virtual_robot_window.ui)
list(TRANSFORM DELTALAB_APP_FORMS PREPEND ${PROJECT_SOURCE_DIR}/ui/)
set(DELTALAB_TS_FILES ${PROJECT_SOURCE_DIR}/translations/deltalab_en.ts)
set_source_files_properties(${DELTALAB_TS_FILES}
    PROPERTIES OUTPUT_LOCATION ${DELTALAB_BUILD_TRANSLATIONS_DIR})
qt_add_translations(deltalab
    TS_FILES ${DELTALAB_TS_FILES}
    SOURCES ${DELTALAB_APP_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${DELTALAB_APP_FORMS}
    LUPDATE_OPTIONS -locations none -no-obsolete
    QM_FILES_OUTPUT_VARIABLE DELTALAB_QM_FILES)
install(FILES ${DELTALAB_QM_FILES} DESTINATION ${DELTALAB_INSTALL_TRANSLATIONSDIR})
