# libFuzzer targets (clang only): cmake -DACCELCAL_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ ...
# scripts/fuzz-smoke builds and runs them all briefly, seeded from tests/fuzz/seeds/.
# accelcal_fuzzer(NAME LIBS...): tests/fuzz/fuzz_NAME.cpp linked with LIBS.
function(accelcal_fuzzer name)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${ARGN} accelcal_warnings)
    target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

accelcal_fuzzer(stream_parser accelcal_core)
accelcal_fuzzer(samples_csv accelcal_core)
accelcal_fuzzer(segment accelcal_core)
accelcal_fuzzer(json_readers accelcal_adapters)
