# The use cases the command line and the GUI share, in plain C++ types: one function per
# operation, one request struct in, one outcome struct out; the adapters turn the outcome into
# files (adapters/formats) and text.
target_sources(accelcal_core PRIVATE session_fit.cpp trial_overlap.cpp gravity_norm_fit.cpp
                                     session_design.cpp)
