# accelcal_adapters: the Qt adapters at the edge of the Qt-free core: the file formats (JSON),
# the live sources and the recorder (serial port, pty, simulator, replay), the session store,
# and the use cases the CLI and the GUI share. QtCore and QtSerialPort, no Widgets.
add_library(accelcal_adapters ${ACCELCAL_LIBRARY_TYPE})
target_link_libraries(accelcal_adapters PUBLIC accelcal_core Qt6::Core PRIVATE accelcal_warnings)
accelcal_precompile(accelcal_adapters ${ACCELCAL_PCH_QT})
accelcal_unity(accelcal_adapters 6)
add_subdirectory(formats)
add_subdirectory(acquire)
add_subdirectory(usecase)
# The JSON readers the fuzzers drive (tests/fuzz).
accelcal_fuzzed(accelcal_adapters "/adapters/formats/[^/]*\\.cpp$")
