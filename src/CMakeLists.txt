# One folder per module, one target per folder; dependencies point one way (docs/design.md §2):
# core <- sim, link <- app; cli uses core and link.
# DELTALAB_MODULES can narrow the build while working on one module (tests follow it).
set(DELTALAB_MODULES "core;sim;link;app;cli" CACHE STRING "Modules to build")
foreach(module ${DELTALAB_MODULES})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
        add_subdirectory(${module})
    endif()
endforeach()
