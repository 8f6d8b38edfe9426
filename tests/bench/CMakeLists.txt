find_package(benchmark REQUIRED)
# accelcal_benchmark(NAME LIBS...): tests/bench/bench_NAME.cpp, built as bench_NAME (not run by ctest).
function(accelcal_benchmark name)
    add_executable(bench_${name} bench_${name}.cpp)
    target_link_libraries(bench_${name} PRIVATE benchmark::benchmark ${ARGN} accelcal_warnings)
    set_target_properties(bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()

accelcal_benchmark(csv accelcal_core)
accelcal_benchmark(stream_parser accelcal_qtio)
accelcal_benchmark(static_fit accelcal_core)
target_compile_definitions(bench_static_fit PRIVATE ACCELCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
accelcal_benchmark(fit accelcal_core)
accelcal_benchmark(mlp accelcal_core)
