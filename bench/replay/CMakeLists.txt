# deltalab_bench_replay: point-list replay throughput (points per second) through ReplayDriver +
# RobotLink and through `deltactl replay`, against a `deltasim --instant` process, with a
# libmodbus client doing the same protocol work against the same process in the same run as
# the baseline (docs/benchmarks.md, "Replay throughput").
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
    pkg_check_modules(LIBMODBUS QUIET IMPORTED_TARGET libmodbus)
endif()
if(NOT TARGET deltasim OR NOT TARGET deltactl OR NOT TARGET deltalab::link OR NOT LIBMODBUS_FOUND)
    message(STATUS "bench/replay skipped: needs deltasim, deltactl, the link module and libmodbus")
    return()
endif()
# The baseline replay client: libmodbus only, a program of its own, so that `deltactl replay` can
# be compared with it process start included.
add_executable(deltalab_libmodbus_replay libmodbus_replay_client.cpp)
target_link_libraries(deltalab_libmodbus_replay
    PRIVATE deltalab::core PkgConfig::LIBMODBUS deltalab::warnings)
add_executable(deltalab_bench_replay replay_bench.cpp)
target_link_libraries(deltalab_bench_replay
    PRIVATE benchmark::benchmark deltalab::link PkgConfig::LIBMODBUS deltalab::warnings)
target_compile_definitions(deltalab_bench_replay PRIVATE
    DELTALAB_DELTASIM_PATH="$<TARGET_FILE:deltasim>"
    DELTALAB_DELTACTL_PATH="$<TARGET_FILE:deltactl>"
    DELTALAB_LIBMODBUS_REPLAY_PATH="$<TARGET_FILE:deltalab_libmodbus_replay>")
# The peers it starts are part of what it measures: build them with it.
add_dependencies(deltalab_bench_replay deltasim deltactl deltalab_libmodbus_replay)
