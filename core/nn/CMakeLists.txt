target_sources(accelcal_core PRIVATE mlp.cpp train.cpp)
