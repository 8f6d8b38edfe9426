# accelcal_core: Qt-free numerics on Eigen. Each sub-folder adds its sources with target_sources().
add_library(accelcal_core STATIC)
target_include_directories(accelcal_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(accelcal_core PUBLIC Eigen3::Eigen PRIVATE accelcal_warnings)
target_compile_definitions(accelcal_core PUBLIC EIGEN_MPL2_ONLY)

add_subdirectory(model)
add_subdirectory(io)
add_subdirectory(signal)
add_subdirectory(parse)
add_subdirectory(calib)
add_subdirectory(sim)
add_subdirectory(firmware)
add_subdirectory(table)
add_subdirectory(nn)
add_subdirectory(verify)

# accelcal_qtio: the thin QtCore layer (file formats, journal) that the CLI uses without Widgets.
add_library(accelcal_qtio STATIC)
target_link_libraries(accelcal_qtio PUBLIC accelcal_core Qt6::Core PRIVATE accelcal_warnings)
add_subdirectory(formats)
add_subdirectory(acquire)
