# tests/<module> mirrors src/<module>. Shared helpers live in tests/support.
# DELTALAB_TEST_MODULES narrows the test folders further (default: every module built).
set(DELTALAB_TEST_MODULES "${DELTALAB_MODULES}" CACHE STRING "Modules whose tests to build")
# tests/install checks the installed tree of the whole build.
foreach(dir support reference core sim link app cli install)
    if(NOT dir MATCHES "^(support|reference|install)$" AND NOT dir IN_LIST DELTALAB_TEST_MODULES)
        continue()
    endif()
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
