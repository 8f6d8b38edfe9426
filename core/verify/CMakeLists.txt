target_sources(accelcal_core PRIVATE metrics.cpp table_pairs.cpp)
