# accelcal_ui: Qt Widgets (main window, live chart, wizard). Filled by the GUI work; until then an
# interface target so the executable links the same way.
add_library(accelcal_ui INTERFACE)
target_link_libraries(accelcal_ui INTERFACE accelcal_qtio accelcal_i18n accelcal_charts
                      accelcal_report)

add_subdirectory(i18n)   # accelcal_i18n: language choice, translations compiled in
add_subdirectory(charts) # accelcal_charts: QChart builders shared by the GUI and the report
add_subdirectory(report) # accelcal_report: the PDF calibration certificate
