# Per-case ctest timeouts. tests/CMakeLists.txt adds this file to TEST_INCLUDE_FILES, so ctest
# reads it after the cases gtest_discover_tests listed (tst_NAME_TESTS are their lists).
#
# The rule: a case may take 3 times as long as it takes in the slower pass, ASan+UBSan (Debug
# -O1), and never less than 60 s (the floor every case gets from accelcal_test), rounded up to
# 10 s. Its ASan time is the one measured where there is one, otherwise 10 times its release
# time: the largest ratio measured on a case over 1.5 s (Train.Regularisation..., 2.7 s release,
# 27.7 s ASan; numeric code is 4-10 times slower under ASan, real-time pty and GUI cases barely
# slower, so the estimate errs long for those). Release times: the largest of three
# `ctest --preset release -j2` runs on the 2-core machine shared with other builds (load 3.5-4.5,
# 16 Dec 2026); ASan times: the 184 cases an earlier `ctest --preset asan` of main had finished
# on the same machine that day (its Testing/Temporary/LastTest.log.tmp).
# Only the cases the rule gives more than the floor are listed, i.e. an estimated ASan time
# over 20 s. A case that outgrows its entry fails on its timeout: measure it again and update
# the entry; an entry naming a case that is not discovered any more stops ctest.

# accelcal_case_timeout(TARGET CASE RELEASE_MS [ASAN_MS])
function(accelcal_case_timeout target case release_ms)
    if(NOT DEFINED ${target}_TESTS)
        return() # not built: ctest lists ${target}_NOT_BUILT instead
    endif()
    list(FIND ${target}_TESTS "${case}" index) # not IN_LIST: ctest runs this with old policies
    if(index EQUAL -1)
        message(FATAL_ERROR "tests/timeouts.cmake: ${target} has no case ${case} (renamed?)")
    endif()
    if(ARGC GREATER 3)
        set(asan_ms ${ARGV3})
    else()
        math(EXPR asan_ms "10 * ${release_ms}")
    endif()
    math(EXPR seconds "(3 * ${asan_ms} + 9999) / 10000 * 10")
    if(seconds LESS 60)
        set(seconds 60)
    endif()
    # Its cost, the time it is expected to take: a clean build tree has no times of its own yet
    # and ctest starts the costliest cases first, so a long case does not start last and leave
    # the other core idle while it finishes. The acquisition cases keep theirs (they run alone,
    # first: tests/CMakeLists.txt).
    if(NOT target STREQUAL "tst_acquire")
        math(EXPR cost "${asan_ms} / 1000")
        set_tests_properties(${case} PROPERTIES COST ${cost})
    endif()
    set_tests_properties(${case} PROPERTIES TIMEOUT ${seconds})
endfunction()

# Timeout (s) by the rule at the end of each line.
accelcal_case_timeout(tst_cli TableCli.SlideCalibrationAndMlpMeetTheTargets 14767) # 450
# MlpUncertainty: eq. 3.5's five more trainings per campaign; release time of 24 Dec 2026 (one
# ctest -j2 run under load, was 10616).
accelcal_case_timeout(tst_cli
    MlpUncertainty.TheStatedUCoversTheChosenNetworksTrueErrorOnEveryPartAndBeyondTheModel 66760) # 2010
accelcal_case_timeout(tst_acquire
    SimDeviceVerb.OneKilohertzTenSecondsIntoSerialSourceLosesNothing 10057) # 310
accelcal_case_timeout(tst_core
    NoiseModel.FitUncertaintiesFromTheModelCoverTheSpreadOverSeeds 7450) # 230
accelcal_case_timeout(tst_acquire
    SerialSource.UnplugReplugReportsOnceReconnectsAndMarksOneGap 4730) # 150
accelcal_case_timeout(tst_acquire
    SerialSource.ADeviceRestartedDuringAnOutageKeepsTheOutagesLengthOnTheTimeAxis 4720) # 150
accelcal_case_timeout(tst_gui
    GuiWizard.FullRecommendedPlanOverPtyMatchesTruthAndTheCli 34548 43531) # 140
accelcal_case_timeout(tst_acquire
    RecordVerb.WithNoOptionsItAgreesWithSimDeviceAndKeepsEverySample 4100) # 130
accelcal_case_timeout(tst_acquire
    SimDeviceVerb.UnplugCommandGivesOneReportAReconnectAndOneMarkedGap 3995) # 120
accelcal_case_timeout(tst_core
    Accuracy.NoCellOfTheDefaultPartExportsAWrongCalibration 3780) # 120
# ASan 26.3 s measured (CI run of 16 Dec, beside other work); the quiet part's case by the
# same ratio (38) from its 1.13 s in release.
accelcal_case_timeout(tst_core Estimator.UncertaintiesAreHonestOverManySeeds 690 26330) # 80
accelcal_case_timeout(tst_core
    Estimator.UncertaintiesOfAQuietPartAreHonestAtAHandBuiltFixture 1125 43000) # 130
accelcal_case_timeout(tst_acquire SerialSource.PtyEndToEndExactCounterLosesNothing 3060) # 100
accelcal_case_timeout(tst_acquire
    RecordVerb.KeepingFewerThanHalfTheSamplesFailsWithTheReasonAndTheFix 3150) # 100
accelcal_case_timeout(tst_gui GuiStatic.EdgesMoveAddAndRemoveLikeMakeInterval 3130) # 100
accelcal_case_timeout(tst_gui GuiPersian.WizardPagesAreTranslatedAndRightToLeft 3176) # 100
accelcal_case_timeout(tst_gui
    GuiCertificate.ExportPageButtonWritesTheReportOfTheSessionAndRefusesAReadOnlyFolder 3116) # 100
accelcal_case_timeout(tst_core
    Train.RegularisationKeepsTheNetworkSmoothBetweenClusteredExperiments 2678 27700) # 90
accelcal_case_timeout(tst_gui
    GuiTable.TrainsOffTheGuiThreadAndMatchesTheCoreAndTheCli 2844) # 90
accelcal_case_timeout(tst_gui
    GuiJoint.JointModeOnTheFitPageMatchesTheCliAndIsExportedWithItsPrior 2744) # 90
accelcal_case_timeout(tst_acquire SerialSource.DetectedTimeUnitLosesNoSample 2040) # 70
accelcal_case_timeout(tst_acquire
    RecordVerb.KillNineKeepsWhatTheIntervalWroteAndLeavesAReadableFile 2210) # 70
accelcal_case_timeout(tst_gui
    GuiCertificate.MenuCertifiesTheTablePageWithItsNetwork 2328) # 70
accelcal_case_timeout(tst_core
    ExpandedUncertainty.TheK2IntervalCoversAbout95PercentOfTheTrueErrorsOverSeeds 1850 33300) # 100
accelcal_case_timeout(tst_core Thermal.SoakRecoversTheOffsetDriftWithinItsSigma 1200 22300) # 70
accelcal_case_timeout(tst_core Estimator.VarianceComponentsAndTheStatedUncertaintyHoldOnSmallAndLargePlans 4020) # 130

# Statistical cases: a figure judged over many seeds, cells or a long training, which repeat the
# same code many times. They carry the label "statistics"; the release pass runs them and the
# sanitizer pass (the asan test preset) leaves them out: it looks for memory and undefined-
# behaviour errors, which the other cases find on the same code, and these took half of its time
# (520 of 1070 s of its cases' time, measured 21 Dec 2026). foreign_coverage carries the label too
# (tests/CMakeLists.txt).
# Long real-time cases carry the label "realtime": seconds of a pty streaming at its real rate,
# whose code the shorter acquisition cases run too (the unplug, restart and kill cases stay in
# both passes). The sanitizer pass leaves them out as well: they run alone (RUN_SERIAL), so their
# 14 s were 14 s of its wall time with a core idle.
# Sweeps carry the label "sweep": one kind of output or input (a device, a link, a folder, a
# forced or refused coefficients file, one window under two ids) tried on every verb as a
# process, to hold each verb to the same words and exit codes. The code they reach runs under
# the sanitizers in the in-process cases (OutputFile.*, CoefficientsJson.*, the readers') and in
# each verb's own CLI cases; the release pass runs the sweeps, the sanitizer pass leaves them out
# (43 s of its cases' time, 21 s of its wall time, measured 23 Dec 2026).
# Long numeric cases carry the label "numerics": end-to-end fits (thermal soaks, joint priors,
# the uncertainty budget, a cubic part's MLP) that run the same estimators as shorter cases many
# times over, 3-11 s each under the sanitizers. The shorter cases of each (ThermalCli.Header...,
# ThermalCli.NarrowSwing..., CliJoint.BadInput..., ExpandedUncertainty's other cases, TableCli's
# other cases) keep those estimators under ASan+UBSan; the release pass runs these too. The
# sanitizer pass leaves them out (70 s of its cases' time, measured 23 Dec 2026).
# accelcal_labelled_case(TARGET CASE LABEL)
function(accelcal_labelled_case target case label)
    if(NOT DEFINED ${target}_TESTS)
        return()
    endif()
    list(FIND ${target}_TESTS "${case}" index)
    if(index EQUAL -1)
        message(FATAL_ERROR "tests/timeouts.cmake: ${target} has no case ${case} (renamed?)")
    endif()
    set_tests_properties(${case} PROPERTIES LABELS ${label})
endfunction()

foreach(case
        Estimator.UncertaintiesAreHonestOverManySeeds
        Estimator.UncertaintiesOfAQuietPartAreHonestAtAHandBuiltFixture
        Estimator.VarianceComponentsAndTheStatedUncertaintyHoldOnSmallAndLargePlans
        NoiseModel.FitUncertaintiesFromTheModelCoverTheSpreadOverSeeds
        ExpandedUncertainty.TheK2IntervalCoversAbout95PercentOfTheTrueErrorsOverSeeds
        Accuracy.NoCellOfTheDefaultPartExportsAWrongCalibration
        Thermal.SoakRecoversTheOffsetDriftWithinItsSigma
        SessionDesign.TargetDrivenSessionsStopAtTheTargetAndTheirUHolds
        Train.RegularisationKeepsTheNetworkSmoothBetweenClusteredExperiments
        RailDisplacement.TheLiveCheckCoversEveryHonestSlideOfAnMpu6050AndCatchesWrongReadings)
    accelcal_labelled_case(tst_core ${case} statistics)
endforeach()
accelcal_labelled_case(tst_cli TableCli.SlideCalibrationAndMlpMeetTheTargets statistics)
accelcal_labelled_case(tst_cli
    MlpUncertainty.TheStatedUCoversTheChosenNetworksTrueErrorOnEveryPartAndBeyondTheModel statistics)
foreach(case
        OutputFileCli.EveryVerbWritesToADeviceWithoutReplacingIt
        OutputFileCli.EveryVerbWritesThroughALinkAndKeepsTheFilesMode
        OutputFileCli.EveryVerbRefusesAFolderAtOnceAndLeavesNothingBehind
        CoefficientsCli.AForcedFileIsRefusedByEveryVerbUnlessForcedAndThenEachUseWarns
        CoefficientsCli.EveryVerbRefusesWhatTheValidatorRefusesWithTheSameWords
        CliFit.TheSameWindowUnderTwoTrialIdsIsRefusedByEveryVerbUnlessAllowed)
    accelcal_labelled_case(tst_cli ${case} sweep)
endforeach()
accelcal_labelled_case(tst_acquire SimDeviceVerb.OneKilohertzTenSecondsIntoSerialSourceLosesNothing
                       realtime)
accelcal_labelled_case(tst_acquire RecordVerb.WithNoOptionsItAgreesWithSimDeviceAndKeepsEverySample
                       realtime)
foreach(case
        Thermal.SixPosesSeparateSensitivityFromOffsetDrift
        Thermal.CrossValidationPicksTheOrderTheDriftHas
        ExpandedUncertainty.AnUndeterminedCombinationGetsNoFiniteSmallU
        ExpandedUncertainty.EachSourcesShareFollowsThatSource
        Joint.UnderStatedPriorBiasesNeitherFitsMagnitudeAndTheJointFitSaysSo)
    accelcal_labelled_case(tst_core ${case} numerics)
endforeach()
foreach(case
        ThermalCli.AReferenceOrASoakOutsideWhatWasMeasuredIsRefused
        ThermalCli.SoakThroughThermalFitAndApplyReproducesTheTruth
        TableCli.OnAPartBeyondTheModelTheChosenMlpIsRecommendedWithItsUncertainty
        CliFit.AnImpreciseFixtureIsExportedWithItsUncertaintyAndWithoutBlamingATrial
        CliFit.SlidesOnOneMountShareItsPlacementErrorStatedOrInferred
        CliFit.TheExpandedUncertaintyIsStatedPerAxisWithItsBudgetAndTheTemperatureItHoldsOver
        CliJoint.UnderStatedPriorShowsStrongDependenceAndTheFileRecordsIt)
    accelcal_labelled_case(tst_cli ${case} numerics)
endforeach()
