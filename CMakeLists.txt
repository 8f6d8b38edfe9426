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
# The sanitizer build links the project's libraries as shared objects: each of the ~45 test
# executables then refers to one copy instead of carrying its own (2.1 GB of build tree with
# static ASan libraries, which ran a CI machine out of disk). The release build and the .deb
# stay static.
option(ACCELCAL_SHARED_LIBS "Build the project's libraries as shared libraries" OFF)
if(ACCELCAL_SHARED_LIBS)
    set(ACCELCAL_LIBRARY_TYPE SHARED)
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
if(ACCELCAL_SANITIZE OR ACCELCAL_FUZZ)
    # The fuzzers instrument the libraries they test with ASan as well.
    if(ACCELCAL_FUZZ)
        add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
        add_link_options(-fsanitize=address,undefined)
    endif()
endif()
if(ACCELCAL_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
endif()

add_compile_definitions(QT_NO_KEYWORDS)
# ACCELCAL_VERSION comes from a generated header, not a global define (which recompiled
# everything when the version changed).
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/accelcal_version.h @ONLY)
include_directories(${PROJECT_BINARY_DIR}/generated)

add_subdirectory(core)
if(NOT ACCELCAL_CORE_ONLY)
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
