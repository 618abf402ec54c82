# deltalab_lab_load: a class's pendant-like load (libmodbus clients, one per robot) on one
# deltasim process with N robots, next to the same load on `deltasim --threads 1` in the same
# run (docs/benchmarks.md, "A lab server under a class's pendants"). Not a Google Benchmark
# (so `scripts/bench.sh all` leaves it out): a fixed-length load per run.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
    pkg_check_modules(LIBMODBUS QUIET IMPORTED_TARGET libmodbus)
endif()
if(NOT TARGET deltasim OR NOT LIBMODBUS_FOUND)
    message(STATUS "bench/lab skipped: needs deltasim and libmodbus")
    return()
endif()
find_package(Threads REQUIRED)
add_executable(deltalab_lab_load lab_load.cpp)
target_link_libraries(deltalab_lab_load
    PRIVATE deltalab::core Qt6::Core PkgConfig::LIBMODBUS Threads::Threads deltalab::warnings)
target_compile_definitions(deltalab_lab_load PRIVATE
    DELTALAB_DELTASIM_PATH="$<TARGET_FILE:deltasim>")
add_dependencies(deltalab_lab_load deltasim)
