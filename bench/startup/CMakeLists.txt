# deltalab_startup_baseline: the floor of a Qt Widgets pendant's start-up — a QMainWindow with an
# MDI area, menus and a status bar, nothing else — for scripts/bench_startup.sh, which times it
# and `deltalab --print-ready` in the same run and reads their memory from /proc
# (docs/benchmarks.md, "GUI start-up and memory"). Not a Google Benchmark binary: the harness
# is the script.
if(NOT TARGET deltalab)
    message(STATUS "bench/startup skipped: needs the app module")
    return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Widgets)
add_executable(deltalab_startup_baseline startup_baseline.cpp)
target_link_libraries(deltalab_startup_baseline PRIVATE Qt6::Widgets deltalab::warnings)
# The harness runs both: build deltalab with it.
add_dependencies(deltalab_startup_baseline deltalab)
