cmake_minimum_required(VERSION 3.22)
project(accelcal VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Calibrate three-axis MEMS accelerometers with a rail, a caliper and gravity")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(ACCELCAL_WERROR "Treat compiler warnings as errors" OFF)
option(ACCELCAL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ACCELCAL_BUILD_TESTS "Build the test suite" ON)
option(ACCELCAL_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)
option(ACCELCAL_BUILD_GUI_TESTS "Build the widgets' tests (with ACCELCAL_BUILD_TESTS)" ON)
option(ACCELCAL_FUZZ "Build the libFuzzer targets (clang only; see scripts/fuzz-smoke)" OFF)
# The Qt-free numerics alone: accelcal_core, the tests that use nothing else, and the
# benchmarks on it. No Qt package is looked for (tests/core_only_test.sh checks that).
option(ACCELCAL_CORE_ONLY "Build only accelcal_core and its tests, without Qt" OFF)
option(ACCELCAL_UNITY_LIBS "Build the libraries (core, adapters, ui) in unity batches (core/CMakeLists.txt)" ON)
# The sanitizer build links the project's libraries as shared objects: each of the ~45 test
# executables then refers to one copy instead of carrying its own (2.1 GB of build tree with
# static ASan libraries, which ran a CI machine out of disk). The release build and the .deb
# stay static.
option(ACCELCAL_SHARED_LIBS "Build the project's libraries as shared libraries" OFF)
if(ACCELCAL_SHARED_LIBS)
    set(ACCELCAL_LIBRARY_TYPE SHARED)
    # Each library calls its own copies of the inline and template functions it was compiled
    # with, not those of the executable that loads it: a test built at -O0 (ACCELCAL_TEST_OPTIONS)
    # otherwise lends the library its unoptimised Eigen kernels (a thermal case took 7× longer).
    add_link_options($<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,SHARED_LIBRARY>:-Wl,-Bsymbolic-functions>)
else()
    set(ACCELCAL_LIBRARY_TYPE STATIC)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(NOT ACCELCAL_CORE_ONLY)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets SerialPort Charts LinguistTools)
    qt_standard_project_setup()
endif()

# Project-wide warning policy, applied per target through accelcal_warnings().
add_library(accelcal_warnings INTERFACE)
target_compile_options(accelcal_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
                       -Wconversion -Wno-sign-conversion -Wdouble-promotion -Wformat=2)
if(ACCELCAL_WERROR)
    target_compile_options(accelcal_warnings INTERFACE -Werror)
endif()
if(ACCELCAL_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
endif()
# The fuzzers (tests/fuzz) are built in the sanitizer tree (the asan preset uses clang): the
# libraries they read with get libFuzzer's coverage instrumentation there (accelcal_fuzzed()),
# the rest of the tree none. Without ACCELCAL_SANITIZE they get ASan + UBSan of their own.
if(ACCELCAL_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "ACCELCAL_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
    endif()
    if(NOT ACCELCAL_SANITIZE)
        add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
        add_link_options(-fsanitize=address,undefined)
    endif()
endif()
# accelcal_unity(TARGET N): TARGET's sources compiled in batches of N per translation unit when
# ACCELCAL_UNITY_LIBS is on (the default: it shortens a build by a fifth; off, each file alone).
function(accelcal_unity target n)
    if(ACCELCAL_UNITY_LIBS)
        set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${n})
    endif()
endfunction()

# accelcal_fuzzed(TARGET REGEX): the sources of TARGET whose path matches REGEX get libFuzzer's
# coverage instrumentation (the readers and parsers the fuzzers drive); the numerics the tests
# spend their time in get none. Call it after the target's sources are added.
function(accelcal_fuzzed target regex)
    if(ACCELCAL_FUZZ)
        get_target_property(sources ${target} SOURCES)
        list(FILTER sources INCLUDE REGEX "${regex}")
        # Without the target's precompiled headers (clang refuses a PCH built without the flag)
        # and out of its unity batches, which share one set of options.
        set_source_files_properties(${sources} TARGET_DIRECTORY ${target}
                                    PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link
                                               SKIP_PRECOMPILE_HEADERS ON
                                               SKIP_UNITY_BUILD_INCLUSION ON)
    endif()
endfunction()

# The tests and the widgets do little arithmetic of their own: compiled at a lower optimisation
# level they build in about half the time, and the numerics they call keep the build type's
# (docs/development.md). The presets set these; empty: the build type's flags.
set(ACCELCAL_TEST_OPTIONS "" CACHE STRING "Extra compile options for tests/ (e.g. -O1)")
set(ACCELCAL_UI_OPTIONS "" CACHE STRING "Extra compile options for ui/ (e.g. -O0)")
add_compile_definitions(QT_NO_KEYWORDS)
# Precompiled headers: the standard library and Eigen parsed once per target, not once per file
# (and Qt's for the Qt layers). accelcal_precompile(TARGET [HEADER...]).
set(ACCELCAL_PCH_STD <algorithm> <cmath> <cstdio> <filesystem> <functional> <limits> <memory>
                     <optional> <random> <string> <vector>)
set(ACCELCAL_PCH_EIGEN <Eigen/Dense>)
set(ACCELCAL_PCH_QT <QString> <QStringList> <QJsonDocument> <QJsonObject> <QJsonArray> <QFileInfo>)
function(accelcal_precompile target)
    target_precompile_headers(${target} PRIVATE ${ACCELCAL_PCH_STD} ${ACCELCAL_PCH_EIGEN} ${ARGN})
endfunction()
# ACCELCAL_VERSION comes from a generated header, not a global define (which recompiled
# everything when the version changed).
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/accelcal_version.h @ONLY)
include_directories(${PROJECT_BINARY_DIR}/generated)

# The sensor firmware (firmware/, docs/firmware.md), cross-compiled with Debian's gcc-avr +
# avr-libc. On by default where the tests are built and avr-gcc is found (CI installs it, so CI
# compiles every program); the app alone (scripts/run, scripts/check-deps --app) does not look
# for avr-gcc, and neither does the sanitizer tree: the sanitizers add nothing to a
# cross-compiled program. -DACCELCAL_BUILD_FIRMWARE=ON asks for it anywhere.
set(avr_default OFF)
if(ACCELCAL_BUILD_TESTS AND NOT ACCELCAL_SANITIZE AND NOT DEFINED ACCELCAL_BUILD_FIRMWARE)
    find_program(ACCELCAL_AVR_GCC avr-gcc)
    find_program(ACCELCAL_AVR_OBJCOPY avr-objcopy)
    if(ACCELCAL_AVR_GCC AND ACCELCAL_AVR_OBJCOPY)
        set(avr_default ON)
    endif()
endif()
option(ACCELCAL_BUILD_FIRMWARE "Build the ATmega328P firmware (needs gcc-avr, avr-libc)" ${avr_default})
if(ACCELCAL_BUILD_FIRMWARE)
    find_program(ACCELCAL_AVR_GCC avr-gcc)
    find_program(ACCELCAL_AVR_OBJCOPY avr-objcopy)
    if(NOT ACCELCAL_AVR_GCC OR NOT ACCELCAL_AVR_OBJCOPY)
        message(FATAL_ERROR "ACCELCAL_BUILD_FIRMWARE needs avr-gcc and avr-objcopy (apt-get install gcc-avr avr-libc binutils-avr)")
    endif()
    add_subdirectory(firmware)
endif()

add_subdirectory(core)
if(NOT ACCELCAL_CORE_ONLY)
    add_subdirectory(adapters)
    add_subdirectory(ui)
    add_subdirectory(app)
endif()

if(ACCELCAL_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(ACCELCAL_FUZZ)
    add_subdirectory(tests/fuzz)
endif()

if(NOT ACCELCAL_CORE_ONLY)
    include(cmake/packaging.cmake)
endif()
