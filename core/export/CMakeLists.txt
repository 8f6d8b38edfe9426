target_sources(accelcal_core PRIVATE reduced_model.cpp target_files.cpp)
