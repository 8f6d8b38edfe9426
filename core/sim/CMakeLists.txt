target_sources(accelcal_core PRIVATE virtual_sensor.cpp bench.cpp session_sim.cpp
                                     sensor_presets.cpp operator.cpp accuracy.cpp soak.cpp
                                     sequential_session.cpp)
target_sources(accelcal_core PRIVATE table_sim.cpp)
