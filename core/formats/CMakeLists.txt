target_sources(accelcal_qtio PRIVATE json_util.cpp coefficients_json.cpp session_json.cpp fit_coefficients.cpp)
target_sources(accelcal_qtio PRIVATE mlp_json.cpp)
target_include_directories(accelcal_qtio PUBLIC ${PROJECT_SOURCE_DIR})
target_sources(accelcal_qtio PRIVATE table_data.cpp noise_json.cpp)
