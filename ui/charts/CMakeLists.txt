# accelcal_charts: functions that build a QChart from data (residuals per trial, verification
# overlay per axis) and render one into any QPainter. The GUI's results and verification pages
# and the PDF certificate use the same code.
add_library(accelcal_charts ${ACCELCAL_LIBRARY_TYPE} charts.cpp charts.h
            analysis_charts.cpp analysis_charts.h) # loss, scatter, Allan, static intervals
target_link_libraries(accelcal_charts PUBLIC accelcal_core Qt6::Charts Qt6::Widgets
                      PRIVATE accelcal_warnings)
target_include_directories(accelcal_charts PUBLIC ${PROJECT_SOURCE_DIR})
