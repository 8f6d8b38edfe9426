target_sources(accelcal_core PRIVATE input_error.cpp input_file.cpp output_file.cpp strformat.cpp samples_csv.cpp)
