cmake_minimum_required(VERSION 3.22)

# The one version: --version of every program, the package, the AppStream release and the
# Debian changelog all come from here (cmake/DeltaLabInstallLayout.cmake). Bump the date with it.
project(DeltaLab
    VERSION 0.1.0
    DESCRIPTION "Teaching pendant for a virtual delta robot"
    LANGUAGES CXX)
set(DELTALAB_RELEASE_DATE "2026-12-16")
set(DELTALAB_MAINTAINER "DeltaLab maintainers <maintainers@users.noreply.deltalab.example>")

# Tests and benchmarks only when DeltaLab is the top-level project (cmake_template rule).
string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" DELTALAB_TOP_LEVEL)
option(DELTALAB_BUILD_TESTS "Build the GoogleTest suite" ${DELTALAB_TOP_LEVEL})
option(DELTALAB_BUILD_BENCH "Build the Google Benchmark binaries" ${DELTALAB_TOP_LEVEL})
option(DELTALAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DELTALAB_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(DELTALAB_FUZZ "Build the libFuzzer targets in fuzz/ (clang; instruments the whole build)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(DeltaLabWarnings)
include(DeltaLabSanitizers)
include(DeltaLabModules)
include(DeltaLabInstallLayout)
if(DELTALAB_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "DELTALAB_FUZZ needs clang (CXX=clang++)")
    endif()
    # Coverage for libFuzzer and ASan+UBSan everywhere; the fuzzers add the libFuzzer main.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Qt is for the modules above core (sim server, link, app); core never links it.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Network SerialBus)

add_subdirectory(src)
if(TARGET deltalab_app)
    add_subdirectory(tools)
endif()
# What `cmake --install` adds beside the programs (desktop entry, service, man pages, docs).
add_subdirectory(packaging)

if(DELTALAB_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
    include(GoogleTest)
    add_subdirectory(tests)
endif()

if(DELTALAB_FUZZ)
    enable_testing()
    add_subdirectory(fuzz)
endif()

if(DELTALAB_BUILD_BENCH)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()

# Every source of the full build is in a list (cmake/DeltaLabModules.cmake).
if(DELTALAB_MODULES STREQUAL "core;sim;link;app;cli")
    set(_listed_dirs)
    foreach(module ${DELTALAB_MODULES})
        list(APPEND _listed_dirs ${PROJECT_SOURCE_DIR}/src/${module})
        if(DELTALAB_BUILD_TESTS AND module IN_LIST DELTALAB_TEST_MODULES)
            list(APPEND _listed_dirs ${PROJECT_SOURCE_DIR}/tests/${module})
        endif()
    endforeach()
    deltalab_check_sources_listed(${_listed_dirs})
endif()

# The Debian package (cpack -G DEB; scripts/package.sh) — last, once every install rule exists.
include(DeltaLabPackaging)
