target_sources(accelcal_core PRIVATE sensor_model.cpp gravity.cpp)
