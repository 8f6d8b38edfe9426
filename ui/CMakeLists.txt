# accelcal_ui: Qt Widgets (main window, live chart, wizard). Filled by the GUI work; until then an
# interface target so the executable links the same way.
add_library(accelcal_ui INTERFACE)
target_link_libraries(accelcal_ui INTERFACE accelcal_qtio)
