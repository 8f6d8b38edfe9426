target_sources(accelcal_adapters PRIVATE sample_source.h source_worker.h sample_source.cpp
               serial_source.cpp replay_source.cpp recorder.h recorder.cpp
               pty_endpoint.h pty_endpoint.cpp sim_device.h sim_device.cpp
               sim_source.h sim_source.cpp session_store.h session_store.cpp)
target_link_libraries(accelcal_adapters PUBLIC Qt6::SerialPort util)
