#The use cases the command line and the GUI share : one function per operation, one options struct
#in, one result struct out, which the file writers take(issue 14).QtCore only(the file formats).
target_sources(accelcal_qtio PRIVATE session_fit.cpp gravity_norm_fit.cpp mlp_training.cpp
                                     verification_csv.cpp thermal_fit.cpp)
