# The `accelcal` executable: the GUI when started without a verb, otherwise a headless verb.
# Every verb lives in its own cmd_<verb>.cpp and registers itself (see cli.h).
file(GLOB ACCELCAL_VERB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
qt_add_executable(accelcal main.cpp cli.cpp acquire_options.cpp sim_part_options.cpp session_target.cpp
                  ${ACCELCAL_VERB_SOURCES})
target_link_libraries(accelcal PRIVATE accelcal_adapters accelcal_ui accelcal_warnings)
accelcal_precompile(accelcal ${ACCELCAL_PCH_QT})
set_target_properties(accelcal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS accelcal RUNTIME DESTINATION bin)
