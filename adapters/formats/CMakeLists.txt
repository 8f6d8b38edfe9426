target_sources(accelcal_adapters PRIVATE json_util.cpp coefficients_json.cpp session_json.cpp fit_coefficients.cpp)
target_sources(accelcal_adapters PRIVATE mlp_json.cpp)
target_include_directories(accelcal_adapters PUBLIC ${PROJECT_SOURCE_DIR})
target_sources(accelcal_adapters PRIVATE table_data.cpp noise_json.cpp gravity_norm_coefficients.cpp)
