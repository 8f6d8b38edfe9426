# The firmware end to end in simavr (docs/firmware.md): avr_bench (a simavr board with each
# part's register model and the UART on a pty) and avr_e2e.py (the virtual sensor's samples
# through bench, firmware and the real `accelcal record`). Added by tests/CMakeLists.txt when the
# firmware is built and Debian's libsimavr-dev is found; label `avr`. The whole simulated
# session (452 simulated s, ~25 s wall) is scripts/avr-session.
find_path(ACCELCAL_SIMAVR_INCLUDE_DIR sim_avr.h PATH_SUFFIXES simavr)
find_library(ACCELCAL_SIMAVR_LIBRARY simavr)
if(NOT ACCELCAL_SIMAVR_INCLUDE_DIR OR NOT ACCELCAL_SIMAVR_LIBRARY)
    message(STATUS "libsimavr not found (apt-get install libsimavr-dev): no avr tests")
    return()
endif()
find_program(ACCELCAL_AVR_PYTHON3 NAMES python3 REQUIRED)

add_executable(avr_bench avr_bench.cpp)
set_target_properties(avr_bench PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# simavr's headers are C with its own conventions: included as system headers, so the project's
# warnings apply to avr_bench.cpp only.
target_include_directories(avr_bench SYSTEM PRIVATE ${ACCELCAL_SIMAVR_INCLUDE_DIR})
target_link_libraries(avr_bench PRIVATE ${ACCELCAL_SIMAVR_LIBRARY} accelcal_warnings)
add_dependencies(avr_bench accelcal_firmware)

set(avr_e2e ${ACCELCAL_AVR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/avr_e2e.py
            --accelcal $<TARGET_FILE:accelcal> --bench $<TARGET_FILE:avr_bench>
            --firmware ${ACCELCAL_FIRMWARE_DIR})
set(avr_work ${CMAKE_CURRENT_BINARY_DIR}/avr_work)
# accelcal_avr_test(NAME ARGS...): one case in a scratch folder of its own.
function(accelcal_avr_test name)
    add_test(NAME avr.${name} COMMAND ${avr_e2e} --work ${avr_work}/${name} ${ARGN})
    set_tests_properties(avr.${name} PROPERTIES LABELS avr TIMEOUT 120)
endfunction()
foreach(part mpu6050 adxl345 lis3dh)
    accelcal_avr_test(record.${part} record --part ${part})
endforeach()
accelcal_avr_test(record.mpu6050_1khz record --part mpu6050 --elf mpu6050_1khz --odr 1000 --seconds 2)
accelcal_avr_test(record.adxl345_400hz record --part adxl345 --elf adxl345_400hz --odr 400 --seconds 2)
# A part whose clock runs 1.5 times fast: the firmware loses samples, counts each once, prints
# the drop line at most once a second, and record's summary gives the count.
accelcal_avr_test(drops.adxl345 drops --part adxl345 --odr-scale 1.5)
# The part unpowered for a second mid-stream: the error line, the retry, the part set up again,
# the id line again, the samples again.
accelcal_avr_test(recover.mpu6050 recover --part mpu6050)
accelcal_avr_test(error.no_sensor error --part mpu6050 --no-sensor)
accelcal_avr_test(error.wrong_id error --part mpu6050 --wrong-id)
accelcal_avr_test(error.adxl345_wrong_id error --part adxl345 --wrong-id)
accelcal_avr_test(error.lis3dh_wrong_id error --part lis3dh --wrong-id)
# The shortest session that fits: the six faces (static, linear model, 25 simulated s, ~4 s
# wall), recorded through the firmware and fitted as the simulated session is. The slide
# session of the recommended plan (452 simulated s, ~30 s wall) is scripts/avr-session.
accelcal_avr_test(session.faces session --part mpu6050 --plan faces)
