find_package(GTest REQUIRED)
if(NOT ACCELCAL_CORE_ONLY)
    find_package(Qt6 REQUIRED COMPONENTS Test)
endif()

# The real recordings the tests read (tests/data/README.md) are kept compressed in the
# repository and unpacked here when configuring: ${ACCELCAL_TEST_DATA_DIR}/xsens/xsens_acc.txt.
# Without the archive the tests that read it fail, naming the missing file.
set(ACCELCAL_TEST_DATA_DIR ${CMAKE_CURRENT_BINARY_DIR}/data)
set(ACCELCAL_XSENS_ARCHIVE ${CMAKE_CURRENT_SOURCE_DIR}/data/xsens/xsens_acc.tar.xz)
if(EXISTS ${ACCELCAL_XSENS_ARCHIVE})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ACCELCAL_XSENS_ARCHIVE})
    file(ARCHIVE_EXTRACT INPUT ${ACCELCAL_XSENS_ARCHIVE} DESTINATION ${ACCELCAL_TEST_DATA_DIR}/xsens)
else()
    message(WARNING "${ACCELCAL_XSENS_ARCHIVE} is missing: the tests reading the Xsens recording will fail")
endif()
# imucal's example (tests/data/imucal/README.md): the samples unpacked beside the manifest.
set(ACCELCAL_IMUCAL_ARCHIVE ${CMAKE_CURRENT_SOURCE_DIR}/data/imucal/samples.tar.xz)
if(EXISTS ${ACCELCAL_IMUCAL_ARCHIVE})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ACCELCAL_IMUCAL_ARCHIVE})
    file(ARCHIVE_EXTRACT INPUT ${ACCELCAL_IMUCAL_ARCHIVE} DESTINATION ${ACCELCAL_TEST_DATA_DIR}/imucal)
    foreach(f session.json expected.csv)
        configure_file(${CMAKE_CURRENT_SOURCE_DIR}/data/imucal/${f} ${ACCELCAL_TEST_DATA_DIR}/imucal/${f} COPYONLY)
    endforeach()
else()
    message(WARNING "${ACCELCAL_IMUCAL_ARCHIVE} is missing: the test reading imucal's example will fail")
endif()

include(GoogleTest)

# accelcal_test(NAME [RUN_SERIAL] [FILTER PATTERN] SOURCES FILE... LIBS LIB...): one GoogleTest
# executable tst_NAME per layer (core, cli, acquire, report, gui) built from the files
# tests/tst_FILE.cpp; one executable per file linked and listed 52 of them, twice per gate. Each
# case is a ctest test of its own, named Suite.Case (run one with
# `ctest --preset release -R '^Suite\.Case$'`, or `build/release/tests/tst_core
# --gtest_filter='Suite.*'`), in a process of its own, so the files of a layer share no state.
# The cases are listed by running the executable with --gtest_list_tests when ctest starts
# (DISCOVERY_MODE PRE_TEST), again only after it was rebuilt, not at build time. Every case runs
# with QT_QPA_PLATFORM=offscreen and knows where the accelcal executable is; its timeout is the
# 60 s floor unless tests/timeouts.cmake gives it more (the rule is there). RUN_SERIAL: each
# case runs alone, none beside it, and they run first. FILTER: a --gtest_filter for the cases
# ctest lists (to leave out a helper that only another case of the executable runs).
# Each executable is a unity build: its files compiled twelve to a translation unit, so that the
# headers, GoogleTest's and Eigen's templates are instantiated and optimised once per batch (the
# tests built in about half the time). Each file keeps its helpers and cases in a namespace named
# after it (tst_FILE), so that the files of a batch cannot collide. -DACCELCAL_UNITY_TESTS=OFF
# compiles them one by one (to find which file an error message means, say). The common headers
# (GoogleTest, Eigen, the standard library, Qt for the Qt layers) are precompiled per executable
# where ACCELCAL_TEST_PCH says.
option(ACCELCAL_UNITY_TESTS "Build the test executables as unity builds" ON)
# A unity batch parses the common headers once already, so at -O1 their precompiled header only
# adds a step before the batches start (the release tree built 26 s faster without); at -O0,
# where parsing is most of a batch's time, it still pays (the sanitizer tree, 16 s). The presets
# choose; without a unity build the headers are always precompiled.
option(ACCELCAL_TEST_PCH "Precompile the tests' common headers" ON)
if(NOT ACCELCAL_UNITY_TESTS)
    set(ACCELCAL_TEST_PCH ON)
endif()
function(accelcal_test name)
    cmake_parse_arguments(PARSE_ARGV 1 arg "RUN_SERIAL" "FILTER" "SOURCES;LIBS;PCH")
    list(TRANSFORM arg_SOURCES PREPEND tst_)
    list(TRANSFORM arg_SOURCES APPEND .cpp)
    # support/test_store.cpp: the calibration history of what the tests export goes under the
    # build tree (ACCELCAL_STORE), never into the user's data folder.
    add_executable(tst_${name} ${arg_SOURCES} support/test_store.cpp)
    target_link_libraries(tst_${name} PRIVATE accelcal_test_support GTest::gtest_main
                                              ${arg_LIBS} accelcal_warnings)
    if(ACCELCAL_TEST_PCH)
        accelcal_precompile(tst_${name} <gtest/gtest.h> ${arg_PCH})
    endif()
    target_compile_options(tst_${name} PRIVATE ${ACCELCAL_TEST_OPTIONS})
    # No test declares a QObject: no moc step for any of them.
    set_target_properties(tst_${name} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF
                          UNITY_BUILD ${ACCELCAL_UNITY_TESTS} UNITY_BUILD_BATCH_SIZE 12)
    if(TARGET accelcal)
        add_dependencies(tst_${name} accelcal)
    endif()
    # fontconfig keeps its caches for the life of the process: not our leak (tests/lsan.supp).
    # LSAN_OPTIONS is its own property: the script gtest_discover_tests generates splits a list
    # value (ENVIRONMENT "A=1;B=2") into separate arguments, whatever the escaping.
    set(properties
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
        ENVIRONMENT_MODIFICATION "LSAN_OPTIONS=set:suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp"
        TIMEOUT 60)
    if(arg_RUN_SERIAL)
        # First (the highest COST starts first when ctest has no times of its own yet): run at
        # the end, they waited for the last long parallel case, leaving a core idle meanwhile.
        list(APPEND properties RUN_SERIAL TRUE COST 1000)
    endif()
    gtest_discover_tests(tst_${name}
        DISCOVERY_MODE PRE_TEST
        DISCOVERY_TIMEOUT 60 # the listing of an ASan binary on a loaded machine
        TEST_LIST tst_${name}_TESTS
        TEST_FILTER "${arg_FILTER}"
        PROPERTIES ${properties})
endfunction()

# The checks of the scripts and the configuration run once, in the release pass: the sanitizers
# add nothing to a shell script.
if(NOT ACCELCAL_SANITIZE)
    # scripts/check-deps refuses a package list without libqt6opengl6-dev (Debian only: dpkg,
    # apt-cache).
    find_program(ACCELCAL_DPKG dpkg)
    find_program(ACCELCAL_APT_CACHE apt-cache)
    if(ACCELCAL_DPKG AND ACCELCAL_APT_CACHE)
        add_test(NAME check_deps COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_deps_test.sh)
        set_tests_properties(check_deps PROPERTIES TIMEOUT 300)
    endif()
    # scripts/test stops before building when the disk has no room for the builds.
    add_test(NAME disk_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disk_check_test.sh)
    set_tests_properties(disk_check PROPERTIES TIMEOUT 30)
    # scripts/check-layers keeps the layers of docs/architecture.md and names what breaks them.
    add_test(NAME check_layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.sh)
    set_tests_properties(check_layers PROPERTIES TIMEOUT 60)
    # scripts/ts-digits (run by scripts/check-translations): Persian translations in Persian digits.
    add_test(NAME ts_digits COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ts_digits_test.sh)
    set_tests_properties(ts_digits PROPERTIES TIMEOUT 30)
    # ACCELCAL_CORE_ONLY configures without Qt (a configure-only check, a few seconds).
    if(NOT ACCELCAL_CORE_ONLY)
        add_test(NAME core_only COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/core_only_test.sh)
        set_tests_properties(core_only PROPERTIES TIMEOUT 120)
    endif()
endif()

# tests/support: compiled once for all the executables (it was compiled into each, 43 times);
# the paths every test knows are its public definitions.
if(TARGET accelcal)
    set(ACCELCAL_EXE_PATH "$<TARGET_FILE:accelcal>")
else()
    set(ACCELCAL_EXE_PATH "") # ACCELCAL_CORE_ONLY: no executable, and no test runs one
endif()
add_library(accelcal_test_support STATIC support/cli_runner.cpp)
set_target_properties(accelcal_test_support PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
target_link_libraries(accelcal_test_support PUBLIC GTest::gtest PRIVATE accelcal_warnings)
target_compile_options(accelcal_test_support PRIVATE ${ACCELCAL_TEST_OPTIONS})
target_include_directories(accelcal_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(accelcal_test_support PUBLIC
    ACCELCAL_EXE="${ACCELCAL_EXE_PATH}"
    ACCELCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ACCELCAL_TEST_DATA_DIR="${ACCELCAL_TEST_DATA_DIR}"
    ACCELCAL_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")

# The tests of accelcal_core alone (all that ACCELCAL_CORE_ONLY builds).
accelcal_test(core LIBS accelcal_core SOURCES
    sensor_model datasheet_figures samples_stream segment window_stats estimator stream_parser
    gravity static_intervals interval_edit gravity_norm robust_lm allan table_kinematics mlp
    verify_metrics noise_floor table_sim joint noise_model accuracy trial_sequencer
    expanded_uncertainty thermal session_fit session_design calibration_change
    firmware_programs diagnosis conformity)

if(ACCELCAL_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()

# The rest: the readers and writers, the command line, acquisition, the certificate and the GUI.
if(NOT ACCELCAL_CORE_ONLY)
    set(qt_core_pch ${ACCELCAL_PCH_QT})
    accelcal_test(cli LIBS accelcal_adapters PCH ${qt_core_pch} SOURCES
        samples_csv output_file bounded_input coefficients_json json_input mlp_json cli_fit
        cli_reference xsens_static static_fit_cli noise_cli export_c thermal_cli table_cli
        cli_joint calibration_history cli_history export_targets firmware_cli
        mlp_uncertainty)
    # Real-time pty timing: run alone, not beside the GUI tests competing for the cores.
    accelcal_test(acquire RUN_SERIAL LIBS accelcal_adapters PCH ${qt_core_pch} SOURCES acquire)
    # The widgets' and the certificate's tests. The sanitizer pass leaves them out
    # (ACCELCAL_BUILD_GUI_TESTS OFF in the asan preset): their work is mostly Qt's painting, and
    # Qt itself is not instrumented, so they gain little there and cost a third of that pass (the
    # certificate's ten cases alone 27 s of its cases' time, 13 s of its wall time, measured
    # 23 Dec 2026); the release pass runs them all.
    # GuiSession.CrashChild is the process CrashThenResumeKeepsEveryCompletedTrial kills.
    if(ACCELCAL_BUILD_GUI_TESTS)
        # Its own main(): a QApplication for the painter.
        accelcal_test(report LIBS accelcal_report accelcal_i18n PCH ${qt_core_pch} SOURCES report)
        accelcal_test(gui FILTER "-GuiSession.CrashChild" LIBS accelcal_ui Qt6::Test
            PCH ${qt_core_pch} <QtWidgets> <QTest> SOURCES
            gui_wizard gui_session live_history gui_table gui_static gui_thermal gui_language
            gui_certificate gui_persian gui_joint gui_source gui_refusal background_job
            gui_target gui_history gui_firmware gui_export_tools)
    endif()
endif()

# The firmware in simavr (tests/avr/CMakeLists.txt), in the release pass only: the sanitizers
# would instrument the simulator, not the firmware.
if(ACCELCAL_BUILD_FIRMWARE AND NOT ACCELCAL_CORE_ONLY AND NOT ACCELCAL_SANITIZE)
    add_subdirectory(avr)
    # GuiFirmware: the GUI's serial source on the firmware in simavr (skipped without them).
    if(TARGET avr_bench AND TARGET tst_gui)
        target_compile_definitions(tst_gui PRIVATE ACCELCAL_AVR_BENCH="$<TARGET_FILE:avr_bench>"
                                                   ACCELCAL_FIRMWARE_DIR="${ACCELCAL_FIRMWARE_DIR}")
        add_dependencies(tst_gui avr_bench)
    endif()
endif()

# Longer timeouts for the slow cases, set when ctest reads the discovered cases. This must come
# after every accelcal_test: ctest includes these files in order, and an entry whose executable's
# case list is not defined yet is skipped as "not built" (the ASan pass then hit the 60 s floor).
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/timeouts.cmake)
if(NOT ACCELCAL_CORE_ONLY)
    add_test(NAME timeouts_apply
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/timeouts_test.sh ${PROJECT_BINARY_DIR})
    set_tests_properties(timeouts_apply PROPERTIES TIMEOUT 120)
endif()

# foreign_coverage (tests/coverage, docs/accuracy.md): fit's expanded uncertainty judged on
# sessions from a second, independent generator (Python + numpy, written from the physical
# description, sharing no code with core/sim). The smoke matrix: 6 cells × 4 fixed seeds (about
# 15 s), no wrong export, RMS err/u_c per axis within 0.25..2.5, and a noise-free session
# recovered. It runs two fits at a time (PROCESSORS 2). The interpreter is the first python3
# (PATH, then /usr/bin) that imports numpy: a pyenv python3 first on PATH often has none.
if(NOT ACCELCAL_CORE_ONLY)
    find_program(ACCELCAL_PYTHON3 NAMES python3)
    set(ACCELCAL_NUMPY_PYTHON "")
    foreach(candidate ${ACCELCAL_PYTHON3} /usr/bin/python3)
        if(NOT ACCELCAL_NUMPY_PYTHON AND EXISTS "${candidate}")
            execute_process(COMMAND "${candidate}" -c "import numpy"
                            RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
            if(numpy_missing EQUAL 0)
                set(ACCELCAL_NUMPY_PYTHON "${candidate}")
            endif()
        endif()
    endforeach()
    if(ACCELCAL_NUMPY_PYTHON)
        add_test(NAME foreign_coverage
                 COMMAND ${ACCELCAL_NUMPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/coverage/coverage_bench.py
                         --matrix smoke --accelcal $<TARGET_FILE:accelcal> --check)
        # Its fits' exports are kept in a calibration history under the build tree, not the
        # user's (support/test_store.cpp does the same for the GoogleTest executables).
        set_tests_properties(foreign_coverage PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS statistics
            ENVIRONMENT "ACCELCAL_STORE=${CMAKE_CURRENT_BINARY_DIR}/tmp/calibration-store")
        # foreign_table_coverage (tests/coverage/table_coverage_bench.py, docs/accuracy.md): the
        # MLP's stated U (docs/physics.md eq. 3.4, 3.5) judged on table experiments from a
        # second generator; 2 cells × 2 fixed seeds (about 15 s on 2 cores): pooled coverage
        # of the true error at least 93 % per axis, RMS error/(U/2) at most 1.3 per cell axis.
        add_test(NAME foreign_table_coverage
                 COMMAND ${ACCELCAL_NUMPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/coverage/table_coverage_bench.py
                         --matrix smoke --accelcal $<TARGET_FILE:accelcal> --check)
        set_tests_properties(foreign_table_coverage PROPERTIES TIMEOUT 120 PROCESSORS 2
                             LABELS statistics)
    else()
        message(WARNING "no python3 with numpy: the foreign coverage tests are not added")
    endif()
endif()
