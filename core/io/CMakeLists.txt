target_sources(accelcal_core PRIVATE input_file.cpp output_file.cpp samples_csv.cpp device_line.cpp)
