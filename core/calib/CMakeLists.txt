target_sources(accelcal_core PRIVATE static_intervals.cpp gravity_norm.cpp)
