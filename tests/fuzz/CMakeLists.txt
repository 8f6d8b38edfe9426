# libFuzzer targets (clang only): cmake -DACCELCAL_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ ...
# scripts/fuzz-smoke builds and runs them briefly.
function(accelcal_fuzzer name)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE accelcal_core accelcal_warnings)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

accelcal_fuzzer(stream_parser)
