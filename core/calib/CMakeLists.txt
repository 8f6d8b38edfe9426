target_sources(accelcal_core PRIVATE plan.cpp)
