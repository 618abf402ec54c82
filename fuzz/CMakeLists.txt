# libFuzzer targets (clang only; configure with -DDELTALAB_FUZZ=ON, see scripts/fuzz.sh).
# The whole build is instrumented for coverage and ASan+UBSan by the top-level CMakeLists.
function(deltalab_fuzzer name)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE ${ARGN} deltalab::warnings)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    # A short, bounded run in the test suite; new inputs go to the build tree, the seeds stay.
    set(found ${CMAKE_CURRENT_BINARY_DIR}/found-${name})
    file(MAKE_DIRECTORY ${found})
    string(REPLACE "fuzz_" "" seeds ${name})
    # A target's dictionary (fuzz/<seeds>.dict), when it has one, and room for long inputs: the
    # deep-nesting class of crash needs thousands of bytes.
    set(dict)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${seeds}.dict)
        set(dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/${seeds}.dict -max_len=16384)
    endif()
    add_test(NAME Fuzz.${name}
        COMMAND ${name} ${found} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${seeds} ${dict}
            -runs=${DELTALAB_FUZZ_RUNS} -seed=${DELTALAB_FUZZ_SEED} -max_total_time=60 -timeout=10
            -rss_limit_mb=2048
            -print_final_stats=1)
endfunction()

set(DELTALAB_FUZZ_RUNS 30000 CACHE STRING "Inputs per fuzz target in the bounded test run")
# A fixed seed makes the bounded run in CI repeatable: a red CI is a real finding, found again
# by the same command. Longer local runs (scripts/fuzz.sh TARGET SECONDS) use random seeds.
set(DELTALAB_FUZZ_SEED 1 CACHE STRING "libFuzzer seed of the bounded test run")
deltalab_fuzzer(fuzz_point_csv deltalab::core)
deltalab_fuzzer(fuzz_tp_program deltalab::core)
deltalab_fuzzer(fuzz_modbus_frames deltalab::sim_model)
deltalab_fuzzer(fuzz_sim_config deltalab::sim)
