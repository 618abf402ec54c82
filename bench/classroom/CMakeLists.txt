# deltalab_classroom_load: the Classroom dashboard's GUI thread (event-loop gap, frame time) and
# its polls over a deltasim lab of 0, 8 and 60 robots, interleaved in one run
# (docs/benchmarks.md, "The Classroom dashboard over 60 robots"). Not a Google Benchmark (so
# `scripts/bench.sh all` leaves it out): a fixed-length window per run. Built with the other
# benches, never run by ctest. Uses the tests' PeerProcess to start deltasim.
if(NOT TARGET deltalab::app OR NOT TARGET deltasim OR NOT TARGET deltalab::test_support)
    message(STATUS "bench/classroom skipped: needs the app module, deltasim and the tests' support")
    return()
endif()
add_executable(deltalab_classroom_load classroom_load.cpp)
target_link_libraries(deltalab_classroom_load
    PRIVATE deltalab::app deltalab::test_support deltalab::warnings)
target_compile_definitions(deltalab_classroom_load PRIVATE
    DELTALAB_DELTASIM_PATH="$<TARGET_FILE:deltasim>")
add_dependencies(deltalab_classroom_load deltasim)
