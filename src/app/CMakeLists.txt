# deltalab::app — the pendant GUI (Qt Widgets, .ui forms in ui/, resources in resources/),
# and the deltalab program. Every .cpp here and every form in ui/ belongs to it.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Svg SvgWidgets Charts)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTOUIC ON)
set(CMAKE_AUTORCC ON)
set(CMAKE_AUTOUIC_SEARCH_PATHS ${PROJECT_SOURCE_DIR}/ui)

file(GLOB DELTALAB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${PROJECT_SOURCE_DIR}/include/deltalab/app/*.h)
list(REMOVE_ITEM DELTALAB_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
# Forms are found through AUTOUIC_SEARCH_PATHS from each `#include "ui_<form>.h"`; listing them
# as sources as well would make two rules for the same header.
add_library(deltalab_app ${DELTALAB_APP_SOURCES} ${PROJECT_SOURCE_DIR}/resources/deltalab.qrc)
add_library(deltalab::app ALIAS deltalab_app)
target_include_directories(deltalab_app PUBLIC ${PROJECT_SOURCE_DIR}/include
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
file(GLOB DELTALAB_APP_FORMS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ui/*.ui)
file(GLOB DELTALAB_TS_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/translations/*.ts)
set_source_files_properties(${DELTALAB_TS_FILES}
    PROPERTIES OUTPUT_LOCATION ${DELTALAB_BUILD_TRANSLATIONS_DIR})
qt_add_translations(deltalab
    TS_FILES ${DELTALAB_TS_FILES}
    SOURCES ${DELTALAB_APP_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${DELTALAB_APP_FORMS}
    LUPDATE_OPTIONS -locations none -no-obsolete
    QM_FILES_OUTPUT_VARIABLE DELTALAB_QM_FILES)
install(FILES ${DELTALAB_QM_FILES} DESTINATION ${DELTALAB_INSTALL_TRANSLATIONSDIR})
