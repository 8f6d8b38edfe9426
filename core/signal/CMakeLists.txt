target_sources(accelcal_core PRIVATE window_stats.cpp segment.cpp allan.cpp rail_displacement.cpp
               sample_history.cpp stillness.cpp trial_sequencer.cpp)
