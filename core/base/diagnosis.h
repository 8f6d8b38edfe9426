#pragma once
/// \file diagnosis.h
/// A diagnosis as data: why a calibration is refused or imprecise, and what to do, as a code with
/// its numbers (units fixed by the code) and the names it cites (axes, trials), worded at the
/// edge. The command line prints english() (the words it has always printed); the GUI and the
/// certificate word the same code through tr() in the user's language, with the locale's digits
/// (ui/i18n/diagnosis_text.h). Every code, what its numbers are and its English wording are in
/// diagnosisCodes(); docs/formats.md, "Diagnoses", lists them. Qt-free.

#include <iosfwd>
#include <string>
#include <vector>

namespace accelcal {

enum class DiagnosisCode {
    None, ///< no diagnosis (an empty refusal): worded as nothing
    // Why segmentation rejects a trial (core/signal/segment.cpp; TrialFit::rejectReason).
    SegmentTooFewSamples, ///< samples %1
    SegmentNotStill,      ///< motion from s %1, to s %2
    SegmentNoMotion,  ///< window from s %1, to s %2, deviation σ %3, χ² %4, needed %5, factor %6
    SegmentTwoBursts, ///< first from s %1, to s %2, second from s %3, to s %4
    SegmentMotionAtStart, ///< window start s %1
    SegmentMotionAtEnd,   ///< window end s %1
    SegmentNoRestBefore,  ///< stillness s %1, before s %2, needed s %3
    SegmentNoRestAfter,   ///< stillness s %1, after s %2, needed s %3
    // What the technician does in a planned trial (PlannedTrial::instruction); faces are names.
    PlanFaceHold,           ///< face up %1
    PlanFaceSlide,          ///< face up %1, axis along the rail %2
    PlanWedgeSlideLeft,     ///< face on the wedge %1, axis along the rail %2
    PlanWedgeSlideRight,    ///< as PlanWedgeSlideLeft
    PlanWedgeSlideForward,  ///< as PlanWedgeSlideLeft (candidatePlacements)
    PlanWedgeSlideSideways, ///< as PlanWedgeSlideLeft (candidatePlacements)
    PlanWedgeHoldForward,   ///< face on the wedge %1, axis along the rail %2
    PlanWedgeHoldBackward,  ///< as PlanWedgeHoldForward
    PlanWedgeHoldSideways,  ///< as PlanWedgeHoldForward
    PlanBriskPush,          ///< the slide's instruction (sentence) %1
    PlanAsRecorded,         ///< (no numbers): a resumed trial placed without up/along
    // Non-fatal notes of the readers and the static detection.
    SamplesTornLastLine,        ///< file:line (name) %1
    SamplesDeviceCommentUnread, ///< file:line (name) %1, why (the parser's, English) %2
    SessionWindowClippedFirst,  ///< trial (name) %1, end s %2, first sample s %3
    SessionWindowClippedLast,   ///< trial (name) %1, end s %2, last sample s %3
    StaticRestNotWhite,         ///< q99/median %1
    StaticRestNoNoise,          ///< (no numbers)
    StaticMotionInRest,         ///< still part s %1
    // Why the datasheet figures are not available (DatasheetFigures::problem).
    DatasheetTSingular,
    DatasheetNoZeroReading,
    DatasheetZeroDiagonal,
    DatasheetNotPropagated,
    DatasheetAsRecorded, ///< the problem as a coefficients file recorded it (English) %1
    // Why a file cannot be read (InputError::diagnosis(); its where() names the file, line).
    FileIsSocket,        ///< the file's kind (word) %1
    FileCannotOpen,      ///< the file's kind (word) %1, the system's reason (English) %2
    FileCannotRead,      ///< as FileCannotOpen
    FileIsFolder,        ///< the file's kind (word) %1
    FileFifoSilent,      ///< waited s %1
    FileReadError,       ///< as FileCannotOpen
    FileTooLarge,        ///< MB %1, the file's kind (word) %2
    JsonMalformed,       ///< the JSON parser's reason (English) %1
    JsonNotObject,       ///< (no numbers)
    SamplesEmpty,        ///< (no numbers)
    SamplesHeaderOnly,   ///< (no numbers)
    SamplesTimeRepeats,  ///< t s %1, previous t s %2, its line %3
    SamplesTimeGoesBack, ///< t s %1, previous t s %2, its line %3
    SamplesLineTooLong,  ///< bytes %1, bytes %2 (the same)
    // What is wrong with a samples file's line (its where() names file:line).
    SamplesColumnCount,            ///< columns %1, their names (name) %2, found %3
    SamplesValueOutOfRange,        ///< column (name) %1, the field (quoted) %2
    SamplesNotANumber,             ///< column (name) %1, the field (quoted) %2
    SamplesValueNaN,               ///< column (name) %1
    SamplesValueInfinite,          ///< column (name) %1
    SamplesValueBeyondRange,       ///< column (name) %1, value %2, limit %3
    SamplesTemperatureImplausible, ///< column (name) %1, °C %2, from °C %3, to °C %4
    SamplesMixedSeparators,
    SamplesTrailingComma,
    SamplesCommaExpected,         ///< column (name) %1
    SamplesBadHeader,             ///< the header (name) %1, the line (quoted) %2
    SamplesHeaderTooWide,         ///< the header (name) %1
    SamplesHeaderTooWideOptional, ///< the header (name) %1, the optional column (name) %2
    // Why a determined fit disagrees with its data (core/calib/consistency.cpp).
    TrialsRejected,        ///< %1 trials rejected of %2
    TrialsDisagree,        ///< χ²/dof %1, limit %2
    SensitivityOffNominal, ///< axis %1, units per g %2, deviation % %3, nominal units per g %4
    RestsDisagree,         ///< RMS m/s² %1, limit % of g %2
    ModelErrorLarge,       ///< σ_m m/s² %1, limit % of g %2
    PlacementsAtBound,     ///< the fixture-precision bound, ° %1
    SlidesPullAway,        ///< change m/s² %1, limit m/s² %2
    NotConverged,          ///< iterations %1
    // What to do about them (FitResult::advice, in this order).
    AdviceCheckSession,  ///< (no numbers)
    AdviceRedoTrials,    ///< the items: RedoTrialItem, worst first
    RedoTrialItem,       ///< trial %1, normalised residual σ %2
    AdviceNoSingleTrial, ///< flag threshold σ %1
    AdviceForce,         ///< (no numbers): the expert's way out
    /// fit --joint: the stated fixture prior is below / above what the rests say; prior ° %1,
    /// estimate ° %2, its 2σ range ° %3 to %4, mounts %5, the prior to refit with ° %6.
    FixturePriorBelow,
    FixturePriorAbove,
    // A precision target (FitOptions::requireUMg) not reached, and how to reach it.
    PrecisionUnchecked, ///< target mg %1, why (the uncertainty's refusal, sentence) %2
    PrecisionShortfall, ///< k %1, U mg %2, axis %3, target mg %4; the items: the ways to reach it
    MoreMounts,         ///< mounts needed %1, mounts now %2
    BetterFixture,      ///< fixture ° needed %1, fixture ° now %2, fixture share of u_c² % %3
    FixtureCannotReach, ///< fixture share of u_c² % %1
    // Why the model asked for is not determined (FitResult::refusal).
    ModelNotDetermined,              ///< model (word) %1, what (sentence) %2, advice (sentence) %3
    ModelNotDeterminedCoarseFixture, ///< the refusal (sentence) %1, fixture ° %2
    TooFewUsableTrials,              ///< usable trials %1, trials %2
    JointModelNotDetermined,         ///< model (word) %1, combinations %2, tolerance m/s² %3
    // What the trials leave undetermined (Undetermined's what, why and advice).
    SphereWhat, ///< the outputs (axis names) %1
    SphereWhy,
    SphereAdvice,
    CrossTermsWhat,
    CrossTermsWhy,
    CrossTermsAdvice,
    ScaleBiasWhat,
    ScaleBiasWhy,
    ScaleBiasAdvice,
    QuadraticTermsWhat,
    QuadraticTermsWhy,
    QuadraticTermsAdvice,
    CombinationWhat,
    CombinationWhy,
    CombinationAdvice,
    FrameRotationWhat, ///< fit --joint without orientation rows
    FrameRotationWhy,
    FrameRotationAdvice,
    NormDeformationWhat,        ///< fit --joint with norm rows only, the quadratic model
    NormQuadraticNotDetermined, ///< why (also static-fit's refusal of the quadratic model)
    NormDeformationAdvice,
    // Why thermal-fit refuses a soak (ThermalFitOutcome::refusal).
    ThermalNoTemperature,
    ThermalBadOrder,              ///< the order asked for %1
    ThermalNoStillStretches,      ///< the static detection's message (English) %1
    ThermalTooFewBlocks,          ///< blocks %1, block s %2
    ThermalSwingTooSmall,         ///< swing °C %1, from °C %2, to °C %3, order %4, needed °C %5
    ThermalOutsideOperatingRange, ///< from °C %1, to °C %2, range from °C %3, to °C %4
    ThermalReferenceOutsideSoak,  ///< reference °C %1, from °C %2, to °C %3, margin °C %4
    ThermalSensitivityOnePose,    ///< axis %1, level span g %2
    ThermalSensitivityPoses,      ///< axis %1, level span g %2, poses %3
    ThermalNotCrossValidated,
    ThermalRankDeficient,
    // Whether static poses determine a gravity-norm model (PoseDiagnosis::message).
    PosesCounted, ///< poses %1, orientations %2, same within ° %3, unknowns %4, needed %5
    PosesPlanar,  ///< the count (sentence) %1, axis %2, poses to add %3
    PosesTooFew,  ///< the count (sentence) %1, poses to add %2
    // Why a gravity-norm fit is not determined or not converged (GravityNormFit::message).
    NormRankDeficient,     ///< relative singular value %1, the poses (sentence) %2
    NormPoseSigmaCount,    ///< pose σ %1, poses %2
    NormNotConverged,      ///< iterations %1
    NormNotConvergedPlain, ///< (no numbers)
    // Why a gravity-norm fit is not a valid calibration (gravityNormInconsistencies).
    NormSensitivityOffNominal,  ///< axis %1, ratio %2, off % %3, nominal %4, units %5, limit % %6
    NormSensitivityOffOwnScale, ///< as NormSensitivityOffNominal, against the poses' own scale
    NormPoseOutlier, ///< pose %1, σ m/s² %2, off m/s² %3, ratio %4, limit ratio %5, limit % of g %6
    NormResidualsLarge,   ///< RMS m/s² %1, % of g %2, limit % %3; items: NormPoseResidualItem
    NormPoseResidualItem, ///< pose %1, residual m/s² %2
    // Why a norm model cannot be cross-validated, and what to add (CrossValidationAdvice).
    CvAdvice,           ///< why (sentence) %1, what to add (sentence) %2, model (word) %3
    CvFitsNotValidated, ///< model (word) %1, unknowns %2, poses %3, orientations %4, kept %5,
                        ///< each needs %6, needed %7
    CvCannotFit,        ///< model (word) %1, unknowns %2, to fit %3, to validate %4, poses %5,
                        ///< orientations %6
    CvAddPlanar,        ///< axis %1, poses to add %2
    CvAddOnePose,       ///< poses to add %1 (1)
    CvAddPoses,         ///< poses to add %1
    // How the fit chose what it determines (FitResult::notes: core/calib/lsq.cpp, estimator.cpp,
    // consistency.cpp, mounts.cpp).
    FitNoteModelNotDetermined,            ///< model (word) %1, combinations %2, tolerance m/s² %3
    FitNoteSpherePinned,                  ///< (no numbers)
    FitNoteStoppedAtLinear,               ///< (no numbers)
    FitNoteMountsStated,                  ///< mounts %1, trials %2
    FitNoteMountsInferred,                ///< mounts %1, trials %2
    FitNoteAllanNoise,                    ///< (no numbers)
    FitNoteResidualsScaled,               ///< ratio %1, χ²/dof %2
    FitNoteLinearModelError,              ///< model error m/s² %1
    FitNoteStaticModelError,              ///< model error m/s² %1
    FitNoteNotConverged,                  ///< iterations %1
    FitNoteFixtureBeyondChecked,          ///< fixture ° %1, checked up to ° %2
    FitNoteFixtureBeyondCheckedEstimated, ///< as FitNoteFixtureBeyondChecked, σ estimated
    // fit --joint's notes (core/calib/joint.cpp).
    JointNoteImpliedPrecision, ///< implied ° %1, stated ° %2
    JointNoteSummary, ///< norm rows %1, rests %2, poses %3, orientation rows %4, prior ° %5,
                      ///< slide rows %6, rms m/s² %7, iterations %8 (converged)
    JointNoteSummaryNotConverged, ///< as JointNoteSummary, not converged
    JointNoteNotConverged,        ///< (no numbers)
    // fit --joint's prior-sensitivity study (PriorSensitivity::sentence).
    JointSensitivityWeak,   ///< Δf m/s² %1, Δθ σ %2, parameter (name) %3; items: without rows
    JointSensitivityStrong, ///< as JointSensitivityWeak, with the advice
    JointSensitivityNoOrientationRows,             ///< Δf m/s² %1, Δθ σ %2
    JointSensitivityNoOrientationRowsUndetermined, ///< (no numbers)
    // Why no expanded uncertainty can be stated (ExpandedUncertainty::refusal).
    UncertaintyFitNotDetermined,        ///< (no numbers)
    UncertaintyFitNotDeterminedBecause, ///< the fit's refusal (sentence) %1
    UncertaintyNotFinite,               ///< (no numbers)
    UncertaintyUnseenCombination,       ///< model (word) %1
    UncertaintyNotInvertible,           ///< the direction at 1 g, x %1, y %2, z %3 (g)
    UncertaintyNotInvertibleInRange,    ///< the magnitude g %1
    // thermal-fit's notes (ThermalFitOutcome::notes, ThermalFitRun::notes).
    ThermalNoteOrderCv,           ///< order %1, cross-validated RMS mg %2
    ThermalNoteOrderCvChosen,     ///< as ThermalNoteOrderCv, the order chosen
    ThermalNoteShortStretches,    ///< stretches left out %1
    ThermalNoteReferenceFromBase, ///< reference °C %1
    ThermalNoteReferenceSoakMean, ///< (no numbers)
};

struct Diagnosis;

/// One argument of a diagnosis:
/// - a number (how the English prints it: printf's 'd', 'f' or 'g' with `precision`, `sign` for
///   an explicit +);
/// - a name (an axis, a trial id), printed as it is in every language;
/// - a word of diagnosisWords() (a model's name), which the GUI translates;
/// - a sentence: a diagnosis of its own, cited by this one (the refusal cites what is missing).
struct DiagnosisArg
{
    enum class Kind { Number, Name, Word, Sentence };
    Kind kind = Kind::Number;
    double value = 0.0;
    char format = 'g';
    int precision = 3;
    bool sign = false;
    std::string text;                ///< Name, Word
    std::vector<Diagnosis> sentence; ///< Sentence: the one diagnosis cited

    static DiagnosisArg number(double v, char format, int precision, bool sign = false);
    static DiagnosisArg integer(long long v);
    static DiagnosisArg name(std::string text);
    /// Throws std::logic_error for a word not in diagnosisWords() (no translation would exist).
    static DiagnosisArg word(const std::string &word);
    static DiagnosisArg cite(Diagnosis d);
    /// As the English prints it ("0.0341", "+12", "x", "linear", the cited sentence).
    std::string english() const;
};

struct Diagnosis
{
    DiagnosisCode code = DiagnosisCode::None;
    std::vector<DiagnosisArg> args;
    /// A list the wording ends with (the trials to redo, the ways to reach a target), each item
    /// a diagnosis of its own; joined by the code's separator.
    std::vector<Diagnosis> items;

    /// No diagnosis (DiagnosisCode::None): worded as "".
    bool empty() const { return code == DiagnosisCode::None; }
    /// The command line's words ("" for None).
    std::string english() const;
};

/// Prints english() (test messages: `<< f.refusal`).
std::ostream &operator<<(std::ostream &os, const Diagnosis &d);

/// What each code is: its stable name (in JSON and docs), the English template (%1 … %n the args
/// in order, %L the items joined by `join`), and what each argument is, for translators.
struct DiagnosisInfo
{
    DiagnosisCode code;
    const char *name;    ///< "fit.trials_disagree"
    const char *english; ///< "the trials disagree with each other: χ²/dof = %1 …"
    const char *join;    ///< between items ("" when it has none)
    const char *argsAre; ///< "%1: χ²/dof; %2: the largest expected"
};

/// Every code, in DiagnosisCode order (None first, with an empty sentence).
const std::vector<DiagnosisInfo> &diagnosisCodes();
const DiagnosisInfo &diagnosisInfo(DiagnosisCode code);

/// The words a DiagnosisArg::word may hold, in English (the GUI translates each): the models'
/// names as describe(ModelVariant) and toString(NormModel) give them, and "counts" (the raw
/// output's default units).
const std::vector<std::string> &diagnosisWords();

/// `parts` in English joined by `separator`.
std::string englishJoined(const std::vector<Diagnosis> &parts, const char *separator);

} // namespace accelcal
