# tests/<module> mirrors src/<module>. Shared helpers live in tests/support.
# DELTALAB_TEST_MODULES narrows the test folders further (default: every module built).
set(DELTALAB_TEST_MODULES "${DELTALAB_MODULES}" CACHE STRING "Modules whose tests to build")
add_subdirectory(support)
foreach(module core sim link app cli)
    if(module IN_LIST DELTALAB_TEST_MODULES AND module IN_LIST DELTALAB_MODULES)
        add_subdirectory(${module})
    endif()
endforeach()
# The installed tree of the whole build, and the layering the build enforces.
add_subdirectory(install)
add_subdirectory(layering)
