# deltalab_bench_sim: deltasim's Modbus TCP service against a minimal libmodbus server, served
# to the same libmodbus client in the same run; and the model's steps per second.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBMODBUS REQUIRED IMPORTED_TARGET libmodbus)
add_executable(deltalab_bench_sim sim_bench.cpp)
target_link_libraries(deltalab_bench_sim
    PRIVATE deltalab::sim PkgConfig::LIBMODBUS benchmark::benchmark deltalab::warnings)
