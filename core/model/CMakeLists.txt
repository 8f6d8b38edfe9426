target_sources(accelcal_core PRIVATE sensor_model.cpp session.cpp gravity.cpp thermal_model.cpp model_validity.cpp
                                     motion.cpp)
