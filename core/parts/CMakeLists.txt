target_sources(accelcal_core PRIVATE parts.cpp)
