# One folder per module; dependencies point one way (docs/design.md §2):
# core <- sim, link <- app; cli uses core and link.
# DELTALAB_MODULES can narrow the build while working on one module (tests follow it).
set(DELTALAB_MODULES "core;sim;link;app;cli" CACHE STRING "Modules to build")
# Each module publishes only its own headers (cmake/DeltaLabModules.cmake).
foreach(module ${DELTALAB_MODULES})
    add_subdirectory(${module})
endforeach()
