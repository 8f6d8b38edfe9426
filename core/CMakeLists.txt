# accelcal_core: Qt-free numerics on Eigen. Each sub-folder adds its sources with target_sources().
add_library(accelcal_core ${ACCELCAL_LIBRARY_TYPE})
target_include_directories(accelcal_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(accelcal_core PUBLIC Eigen3::Eigen PRIVATE accelcal_warnings)
target_compile_definitions(accelcal_core PUBLIC EIGEN_MPL2_ONLY)
accelcal_precompile(accelcal_core)
set_target_properties(accelcal_core PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF) # no Qt here

add_subdirectory(base)
add_subdirectory(model)
add_subdirectory(parts)
add_subdirectory(io)
add_subdirectory(signal)
add_subdirectory(parse)
add_subdirectory(calib)
add_subdirectory(sim)
add_subdirectory(firmware)
add_subdirectory(export)
add_subdirectory(table)
add_subdirectory(nn)
add_subdirectory(verify)
add_subdirectory(usecase)
# What the fuzzers read with (tests/fuzz): the readers, the stream parser and the segmentation,
# not the model or the window statistics. The coverage hooks cost a call per comparison, and
# those two sit in every simulated sample's and every fit's inner loop (a thermal case ran 2.4
# times longer with them instrumented).
accelcal_fuzzed(accelcal_core "/core/(base|io|parse)/[^/]*\\.cpp$|/core/signal/(segment|stillness)\\.cpp$")
# Unity batches (ACCELCAL_UNITY_LIBS): most of a file's compile time is instantiating the same
# Eigen kernels, which a batch does once (186 s of CPU for this library file by file, 136 s in
# batches of 8). The fuzzed sources keep their own units (their per-file options keep them out of
# a batch).
accelcal_unity(accelcal_core 6)
