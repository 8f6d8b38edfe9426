#include "core/base/diagnosis.h"

#include "core/base/strformat.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <stdexcept>

namespace accelcal {

DiagnosisArg DiagnosisArg::number(double v, char format, int precision, bool sign)
{
    DiagnosisArg a;
    a.value = v;
    a.format = format;
    a.precision = precision;
    a.sign = sign;
    return a;
}

DiagnosisArg DiagnosisArg::integer(long long v)
{
    return number(static_cast<double>(v), 'd', 0);
}

DiagnosisArg DiagnosisArg::name(std::string text)
{
    DiagnosisArg a;
    a.kind = Kind::Name;
    a.text = std::move(text);
    return a;
}

DiagnosisArg DiagnosisArg::word(const std::string &word)
{
    const auto &words = diagnosisWords();
    if (std::find(words.begin(), words.end(), word) == words.end())
        throw std::logic_error("'" + word + "' is not in diagnosisWords()");
    DiagnosisArg a;
    a.kind = Kind::Word;
    a.text = word;
    return a;
}

DiagnosisArg DiagnosisArg::cite(Diagnosis d)
{
    DiagnosisArg a;
    a.kind = Kind::Sentence;
    a.sentence.push_back(std::move(d));
    return a;
}

std::string DiagnosisArg::english() const
{
    if (kind == Kind::Sentence)
        return sentence.empty() ? std::string() : sentence.front().english();
    if (kind != Kind::Number)
        return text;
    if (format == 'd')
        return strformat(sign ? "%+lld" : "%lld", static_cast<long long>(std::llround(value)));
    if (format == 'f')
        return sign ? strformat("%+.*f", precision, value) : strformat("%.*f", precision, value);
    return sign ? strformat("%+.*g", precision, value) : strformat("%.*g", precision, value);
}

const std::vector<DiagnosisInfo> &diagnosisCodes()
{
    // The English is what `accelcal fit` has always printed: scripts grep it.
    static const std::vector<DiagnosisInfo> codes = {
        {DiagnosisCode::None, "none", "", "", "no diagnosis: worded as nothing"},
        // Segmentation's reasons for rejecting a trial (core/signal/segment.cpp).
        {DiagnosisCode::SegmentTooFewSamples, "segment.too_few_samples",
         "the window holds only %1 samples", "", "%1: the samples in the trial's window"},
        {DiagnosisCode::SegmentNotStill, "segment.not_still",
         "not still: motion at t = %1–%2 s (a static trial must be still throughout)", "",
         "%1, %2: when the motion starts and ends, s"},
        {DiagnosisCode::SegmentNoMotion, "segment.no_motion",
         "no motion found between t = %1 and %2 s: the mean never leaves the rest mean by more "
         "than %3σ (χ² %4 of %5 needed) and the variance never rises above %6× the rest noise",
         "",
         "%1, %2: the trial's window, s; %3: the largest deviation of the mean, σ; %4: its χ²; "
         "%5: the χ² that detects motion; %6: the variance factor that detects motion"},
        {DiagnosisCode::SegmentTwoBursts, "segment.two_bursts",
         "two separate motion bursts, at t = %1–%2 s and %3–%4 s: one slide per trial", "",
         "%1, %2: when the first burst starts and ends, s; %3, %4: the second's, s"},
        {DiagnosisCode::SegmentMotionAtStart, "segment.motion_at_start",
         "the motion touches the start of the window (t = %1 s): the trial must begin at rest", "",
         "%1: the window's start, s"},
        {DiagnosisCode::SegmentMotionAtEnd, "segment.motion_at_end",
         "the motion touches the end of the window (t = %1 s): the trial must end at rest", "",
         "%1: the window's end, s"},
        {DiagnosisCode::SegmentNoRestBefore, "segment.no_rest_before",
         "no rest before the slide: only %1 s of stillness before t = %2 s (at least %3 s "
         "needed)",
         "",
         "%1: the stillness before the slide, s; %2: when the slide starts, s; %3: the "
         "stillness needed, s"},
        {DiagnosisCode::SegmentNoRestAfter, "segment.no_rest_after",
         "no rest after the slide: only %1 s of stillness after t = %2 s (at least %3 s needed)",
         "",
         "%1: the stillness after the slide, s; %2: when the slide ends, s; %3: the stillness "
         "needed, s"},
        // The plan's instructions (core/calib/plan.cpp); faces and axes are names (+z, -x).
        {DiagnosisCode::PlanFaceHold, "plan.face_hold", "fixture face %1 up: hold still", "",
         "%1: the fixture face up (+x … -z)"},
        {DiagnosisCode::PlanFaceSlide, "plan.face_slide",
         "fixture face %1 up, axis %2 along the rail", "",
         "%1: the fixture face up; %2: the fixture axis along the rail"},
        {DiagnosisCode::PlanWedgeSlideLeft, "plan.wedge_slide_left",
         "45° wedge, fixture face %1 on the wedge, axis %2 along the rail, leaning left", "",
         "%1: the fixture face on the wedge; %2: the fixture axis along the rail"},
        {DiagnosisCode::PlanWedgeSlideRight, "plan.wedge_slide_right",
         "45° wedge, fixture face %1 on the wedge, axis %2 along the rail, leaning right", "",
         "%1: the fixture face on the wedge; %2: the fixture axis along the rail"},
        {DiagnosisCode::PlanWedgeSlideForward, "plan.wedge_slide_forward",
         "45° wedge, fixture face %1 on the wedge, axis %2 along the rail, wedge leaning forward",
         "", "%1: the fixture face on the wedge; %2: the fixture axis along the rail"},
        {DiagnosisCode::PlanWedgeSlideSideways, "plan.wedge_slide_sideways",
         "45° wedge, fixture face %1 on the wedge, axis %2 along the rail, wedge leaning sideways",
         "", "%1: the fixture face on the wedge; %2: the fixture axis along the rail"},
        {DiagnosisCode::PlanWedgeHoldForward, "plan.wedge_hold_forward",
         "45° wedge leaning forward, fixture face %1 on the wedge, axis %2 along the rail: hold "
         "still",
         "", "%1: the fixture face on the wedge; %2: the fixture axis along the rail"},
        {DiagnosisCode::PlanWedgeHoldBackward, "plan.wedge_hold_backward",
         "45° wedge leaning backward, fixture face %1 on the wedge, axis %2 along the rail: hold "
         "still",
         "", "%1: the fixture face on the wedge; %2: the fixture axis along the rail"},
        {DiagnosisCode::PlanWedgeHoldSideways, "plan.wedge_hold_sideways",
         "45° wedge leaning sideways, fixture face %1 on the wedge, axis %2 along the rail: hold "
         "still",
         "", "%1: the fixture face on the wedge; %2: the fixture axis along the rail"},
        {DiagnosisCode::PlanBriskPush, "plan.brisk_push", "%1, a brisk push", "",
         "%1: the slide's instruction (plan.*)"},
        {DiagnosisCode::PlanAsRecorded, "plan.as_recorded", "as recorded", "",
         "no numbers; a resumed trial whose placement is a rotation matrix"},
        // Non-fatal notes of the readers and of the static detection.
        {DiagnosisCode::SamplesTornLastLine, "samples.torn_last_line",
         "%1: the last line has no line end (a torn write?) and was ignored", "",
         "%1: the file and line (file:line)"},
        {DiagnosisCode::SamplesDeviceCommentUnread, "samples.device_comment_unread",
         "%1: the device comment could not be read (%2) and was ignored", "",
         "%1: the file and line (file:line); %2: why (the parser's words, English)"},
        {DiagnosisCode::SessionWindowClippedFirst, "session.window_clipped_first",
         "trial %1: window end %2 s clipped to the recording's first sample at %3 s", "",
         "%1: the trial's id (quoted); %2: the window end given, s; %3: the first sample's t, s"},
        {DiagnosisCode::SessionWindowClippedLast, "session.window_clipped_last",
         "trial %1: window end %2 s clipped to the recording's last sample at %3 s", "",
         "%1: the trial's id (quoted); %2: the window end given, s; %3: the last sample's t, s"},
        {DiagnosisCode::StaticRestNotWhite, "static.rest_not_white",
         "the initial rest varies far more than white noise would (q99/median = %1): was the "
         "sensor really still? Check the initial-rest duration",
         "", "%1: the 99th percentile of the rest's window variance over its median"},
        {DiagnosisCode::StaticRestNoNoise, "static.rest_no_noise",
         "the initial rest shows no noise at all: the threshold uses the numerical floor of the "
         "rolling variance instead",
         "", "no numbers"},
        {DiagnosisCode::StaticMotionInRest, "static.motion_in_rest",
         "motion inside the initial rest: its longest still part (%1 s) is used", "",
         "%1: the longest still part's duration, s"},
        // Why the datasheet figures are not available (core/calib/datasheet_figures.cpp).
        {DiagnosisCode::DatasheetTSingular, "datasheet.t_singular",
         "T is singular: the model does not invert", "", "no numbers"},
        {DiagnosisCode::DatasheetNoZeroReading, "datasheet.no_zero_reading",
         "no raw reading gives zero specific force (the model does not invert near 0 g)", "",
         "no numbers"},
        {DiagnosisCode::DatasheetZeroDiagonal, "datasheet.zero_diagonal",
         "the model's sensitivity matrix has a zero diagonal entry", "", "no numbers"},
        {DiagnosisCode::DatasheetNotPropagated, "datasheet.not_propagated",
         "the figures' uncertainty could not be propagated (the model does not invert near its "
         "fitted value)",
         "", "no numbers"},
        {DiagnosisCode::DatasheetAsRecorded, "datasheet.as_recorded", "%1", "",
         "%1: the problem as a coefficients file recorded it (English)"},
        // Why a file cannot be read (InputError; where() names the file and line).
        {DiagnosisCode::FileIsSocket, "file.is_socket", "is a socket, not a %1", "",
         "%1: the kind of file expected (samples file, JSON file, ...)"},
        {DiagnosisCode::FileCannotOpen, "file.cannot_open", "cannot open the %1 for reading (%2)",
         "", "%1: the kind of file expected; %2: the system's reason (English)"},
        {DiagnosisCode::FileCannotRead, "file.cannot_read", "cannot read the %1 (%2)", "",
         "%1: the kind of file expected; %2: the system's reason (English)"},
        {DiagnosisCode::FileIsFolder, "file.is_folder", "is a folder, not a %1", "",
         "%1: the kind of file expected"},
        {DiagnosisCode::FileFifoSilent, "file.fifo_silent",
         "is a FIFO that no program wrote to in %1 s: nothing to read (start the program that "
         "writes it first)",
         "", "%1: how long it was waited for, s"},
        {DiagnosisCode::FileReadError, "file.read_error",
         "read error: the %1 could not be read completely (%2)", "",
         "%1: the kind of file expected; %2: the system's reason (English)"},
        {DiagnosisCode::FileTooLarge, "file.too_large", "is larger than %1 MB: this is not a %2",
         "", "%1: the largest such file, MB; %2: the kind of file expected"},
        {DiagnosisCode::JsonMalformed, "json.malformed", "malformed JSON: %1", "",
         "%1: the JSON parser's reason (English)"},
        {DiagnosisCode::JsonNotObject, "json.not_object", "expected a JSON object at the top level",
         "", "no numbers"},
        {DiagnosisCode::SamplesEmpty, "samples.empty",
         "no header and no samples: the file is empty", "", "no numbers"},
        {DiagnosisCode::SamplesHeaderOnly, "samples.header_only",
         "the file has a header but no samples", "", "no numbers"},
        {DiagnosisCode::SamplesTimeRepeats, "samples.time_repeats",
         "t = %1 repeats the previous sample's t = %2 (line %3): t must be strictly increasing", "",
         "%1: the sample's t, s; %2: the previous sample's t, s; %3: the previous line"},
        {DiagnosisCode::SamplesTimeGoesBack, "samples.time_goes_back",
         "t = %1 goes back before the previous sample's t = %2 (line %3): t must be strictly "
         "increasing",
         "", "%1: the sample's t, s; %2: the previous sample's t, s; %3: the previous line"},
        {DiagnosisCode::SamplesLineTooLong, "samples.line_too_long",
         "a line longer than %1 bytes: this is not a samples file (a samples line is under 200 "
         "bytes, a comment under %2)",
         "", "%1, %2: the longest line allowed, bytes (the same number twice)"},
        {DiagnosisCode::SamplesColumnCount, "samples.column_count",
         "expected %1 columns (%2), found %3", "",
         "%1: the columns a line needs; %2: their names (t,ex,ey,ez); %3: the fields found"},
        {DiagnosisCode::SamplesValueOutOfRange, "samples.value_out_of_range",
         "column %1: value %2 is out of range", "",
         "%1: the column's name; %2: the field (quoted)"},
        {DiagnosisCode::SamplesNotANumber, "samples.not_a_number", "column %1: %2 is not a number",
         "", "%1: the column's name; %2: the field (quoted)"},
        {DiagnosisCode::SamplesValueNaN, "samples.value_nan",
         "column %1: value is NaN, which no sensor reports", "", "%1: the column's name"},
        {DiagnosisCode::SamplesValueInfinite, "samples.value_infinite",
         "column %1: value is infinite, which no sensor reports", "", "%1: the column's name"},
        {DiagnosisCode::SamplesValueBeyondRange, "samples.value_beyond_range",
         "column %1: value %2 is beyond ±%3, which no sensor reports", "",
         "%1: the column's name; %2: the value; %3: the largest a sensor reports"},
        {DiagnosisCode::SamplesTemperatureImplausible, "samples.temperature_implausible",
         "column %1: %2 °C is outside %3…%4 °C, which no accelerometer reports (a wrong column, "
         "or a raw register not converted to °C?)",
         "",
         "%1: the column's name (temp_c); %2: the value, °C; %3, %4: the range an accelerometer "
         "reports, °C"},
        {DiagnosisCode::SamplesMixedSeparators, "samples.mixed_separators",
         "mixed separators: commas in a whitespace-separated file", "", "no numbers"},
        {DiagnosisCode::SamplesTrailingComma, "samples.trailing_comma",
         "trailing comma after the last column", "", "no numbers"},
        {DiagnosisCode::SamplesCommaExpected, "samples.comma_expected",
         "expected a comma after column %1", "", "%1: the column's name"},
        {DiagnosisCode::SamplesBadHeader, "samples.bad_header",
         "expected the header '%1', found %2", "",
         "%1: the header expected (t,ex,ey,ez); %2: the line found (quoted)"},
        {DiagnosisCode::SamplesHeaderTooWide, "samples.header_too_wide",
         "the header has more than the 4 columns %1", "", "%1: the header expected (t,ex,ey,ez)"},
        {DiagnosisCode::SamplesHeaderTooWideOptional, "samples.header_too_wide_optional",
         "the header has more than the 4 columns %1 and the optional %2", "",
         "%1: the header expected (t,ex,ey,ez); %2: the optional fifth column (temp_c)"},
        {DiagnosisCode::TrialsRejected, "fit.trials_rejected",
         "%1 of %2 trials were rejected: the rest were too few to trust", "",
         "%1: trials rejected; %2: trials in the session"},
        {DiagnosisCode::TrialsDisagree, "fit.trials_disagree",
         "the trials disagree with each other: χ²/dof = %1 (at most %2 expected) after weighting "
         "by noise, placement precision and model error",
         "", "%1: χ²/dof of the fit; %2: the largest expected"},
        {DiagnosisCode::SensitivityOffNominal, "fit.sensitivity_off_nominal",
         "the %1 sensitivity is %2 units per g, %3 % from the nominal %4: no part is that far off "
         "its datasheet (a wrong range setting, wrong caliper readings or wrong placements)",
         "",
         "%1: the axis (x, y or z); %2: its sensitivity, raw units per g; %3: its deviation from "
         "the nominal, % (signed); %4: the nominal, raw units per g"},
        {DiagnosisCode::RestsDisagree, "fit.rests_disagree",
         "the rests disagree with the fitted model by %1 m/s² RMS (more than %2 % of g): "
         "placements entered wrongly, or the fixture moved during a rest",
         "", "%1: RMS of the static residuals, m/s²; %2: the limit, % of g"},
        {DiagnosisCode::ModelErrorLarge, "fit.model_error_large",
         "the rests disagree with the model by %1 m/s² (1σ) beyond their noise (more than %2 % "
         "of g)",
         "", "%1: the static model error σ_m, m/s²; %2: the limit, % of g"},
        {DiagnosisCode::PlacementsAtBound, "fit.placements_at_bound",
         "the placements disagree with the rests by more than a fixture allows (estimated "
         "precision ran into its %1° limit)",
         "", "%1: the upper limit of the estimated fixture precision, degrees"},
        {DiagnosisCode::SlidesPullAway, "fit.slides_pull_away",
         "the slides pull the fit %1 m/s² away from what the rests alone say (at most %2 m/s² "
         "expected): the caliper readings or the slides' placements disagree with gravity",
         "", "%1: the largest change on the 1 g sphere, m/s²; %2: the largest expected, m/s²"},
        {DiagnosisCode::NotConverged, "fit.not_converged",
         "the fit did not converge in %1 iterations", "", "%1: the iterations made"},
        {DiagnosisCode::AdviceCheckSession, "advice.check_session",
         "check that the session's placements and caliper readings belong to this recording", "",
         "no numbers"},
        {DiagnosisCode::AdviceRedoTrials, "advice.redo_trials",
         "the trials that disagree most are %L: redo them", ", ",
         "%L: the trials, worst first (each advice.redo_trial_item)"},
        {DiagnosisCode::RedoTrialItem, "advice.redo_trial_item", "%1 (%2σ)", "",
         "%1: the trial's id; %2: its normalised residual, σ"},
        {DiagnosisCode::AdviceNoSingleTrial, "advice.no_single_trial",
         "no single trial disagrees by more than %1σ", "",
         "%1: the threshold above which a trial is flagged, σ"},
        {DiagnosisCode::AdviceForce, "advice.force",
         "--force exports anyway, marked as not a valid calibration", "",
         "no numbers; the GUI names its “Export anyway” box instead of --force"},
        {DiagnosisCode::FixturePriorBelow, "advice.fixture_prior_below",
         "the stated fixture prior, %1°, is below the %2° that the plain fit estimates from these "
         "rests (%3–%4°, 2σ, from %5 mounts): the prior is what is wrong, not the trials; refit "
         "with --fixture-precision %6",
         "",
         "%1: the fixture precision stated (fit --joint), degrees; %2: the plain fit's "
         "estimate, degrees; %3, %4: its 2σ range, degrees; %5: the mounts; %6: the precision "
         "to refit with, degrees"},
        {DiagnosisCode::FixturePriorAbove, "advice.fixture_prior_above",
         "the stated fixture prior, %1°, is above the %2° that the plain fit estimates from these "
         "rests (%3–%4°, 2σ, from %5 mounts): the prior is what is wrong, not the trials; refit "
         "with --fixture-precision %6",
         "",
         "%1: the fixture precision stated (fit --joint), degrees; %2: the plain fit's "
         "estimate, degrees; %3, %4: its 2σ range, degrees; %5: the mounts; %6: the precision "
         "to refit with, degrees"},
        {DiagnosisCode::PrecisionUnchecked, "precision.unchecked",
         "the precision target of %1 mg cannot be checked: %2", "",
         "%1: the target U, mg; %2: why the uncertainty could not be stated (uncertainty.*)"},
        {DiagnosisCode::PrecisionShortfall, "precision.shortfall",
         "precision target not reached: U(k=%1) = %2 mg worst at 1 g (%3 axis), above the %4 mg "
         "required (--require-u). To reach it: %L",
         "; ",
         "%1: the coverage factor k; %2: the U reached, mg; %3: the axis; %4: the target, mg; "
         "%L: the ways to reach it (precision.more_mounts, precision.better_fixture, "
         "precision.fixture_cannot_reach)"},
        {DiagnosisCode::MoreMounts, "precision.more_mounts",
         "about %1 mounts in all (now %2) of the kinds already made, as U falls with 1/√mounts", "",
         "%1: the mounts needed; %2: the mounts made"},
        {DiagnosisCode::BetterFixture, "precision.better_fixture",
         "or, on the same trials, a fixture that places to %1° (now %2°: %3 % of u_c²)", "",
         "%1: the fixture precision needed, degrees; %2: the fixture's now, degrees; %3: its share "
         "of u_c², %"},
        {DiagnosisCode::FixtureCannotReach, "precision.fixture_cannot_reach",
         "a better fixture alone cannot reach it (the fixture is %1 % of u_c²)", "",
         "%1: the fixture's share of u_c², %"},
        {DiagnosisCode::ModelNotDetermined, "fit.model_not_determined",
         "the %1 model is not determined by these trials: %2 (%3)", "",
         "%1: the model (linear, quadratic, ...); %2: the first thing left undetermined "
         "(undetermined.*.what); %3: what to add for it (undetermined.*.advice)"},
        {DiagnosisCode::ModelNotDeterminedCoarseFixture, "fit.model_not_determined_coarse_fixture",
         "%1; but with the fixture precision given, %2°, more placements help only slowly (U "
         "falls with 1/√mounts): a fixture with hard stops (about 0.3°) helps more",
         "",
         "%1: why the model is not determined (fit.model_not_determined); %2: the fixture "
         "precision given, degrees"},
        {DiagnosisCode::TooFewUsableTrials, "fit.too_few_usable_trials",
         "only %1 usable trial(s) of %2: nothing can be determined", "",
         "%1: the trials that could be used; %2: the trials in the session"},
        {DiagnosisCode::JointModelNotDetermined, "fit.joint_model_not_determined",
         "the %1 model is not determined: %2 combination(s) with 1σ above %3 m/s²", "",
         "%1: the model (linear, quadratic, ...); %2: the parameter combinations left "
         "undetermined; %3: the tolerance, m/s²"},
        // Undetermined: its what (a parameter combination), why and advice (what to add).
        {DiagnosisCode::SphereWhat, "undetermined.sphere.what",
         "S·E2 + b: the '1 g sphere' combination of outputs %1", "",
         "%1: the output axes it is on (\"x, y, z\")"},
        {DiagnosisCode::SphereWhy, "undetermined.sphere.why",
         "every static pose sits on the 1 g surface, where Ex²+Ey²+Ez² is nearly constant, so "
         "adding c·(Ex²+Ey²+Ez²) and subtracting c from b changes nothing there; rail slides (a "
         "few per cent of g, perpendicular to gravity) see it only faintly",
         "", "no numbers"},
        {DiagnosisCode::SphereAdvice, "undetermined.sphere.advice",
         "add data at other magnitudes: faster slides (≈0.3 g) or the table's rotation "
         "experiments",
         "", "no numbers"},
        {DiagnosisCode::CrossTermsWhat, "undetermined.cross_terms.what", "A (cross-product terms)",
         "", "no numbers"},
        {DiagnosisCode::CrossTermsWhy, "undetermined.cross_terms.why",
         "no static pose has gravity shared between two fixture axes, so Ex·Ey, Ey·Ez and Ez·Ex "
         "never differ from zero enough to be told apart",
         "", "no numbers"},
        {DiagnosisCode::CrossTermsAdvice, "undetermined.cross_terms.advice",
         "add tilted poses on the 45° wedge (gravity split between two axes)", "", "no numbers"},
        {DiagnosisCode::ScaleBiasWhat, "undetermined.scale_bias.what",
         "T and b (scale, misalignment and bias)", "", "no numbers"},
        {DiagnosisCode::ScaleBiasWhy, "undetermined.scale_bias.why",
         "gravity was seen along too few fixture directions to separate the scale of each axis "
         "from its bias",
         "", "no numbers"},
        {DiagnosisCode::ScaleBiasAdvice, "undetermined.scale_bias.advice",
         "add placements with other faces up (each of ±x, ±y, ±z once)", "", "no numbers"},
        {DiagnosisCode::QuadraticTermsWhat, "undetermined.quadratic_terms.what",
         "S (quadratic terms)", "", "no numbers"},
        {DiagnosisCode::QuadraticTermsWhy, "undetermined.quadratic_terms.why",
         "the poses do not separate the squares Ex², Ey², Ez² from the linear terms", "",
         "no numbers"},
        {DiagnosisCode::QuadraticTermsAdvice, "undetermined.quadratic_terms.advice",
         "add the opposite faces (−x, −y, −z up) and wedge poses", "", "no numbers"},
        {DiagnosisCode::CombinationWhat, "undetermined.combination.what",
         "a combination of the parameters", "", "no numbers"},
        {DiagnosisCode::CombinationWhy, "undetermined.combination.why",
         "the trials do not constrain it", "", "no numbers"},
        {DiagnosisCode::CombinationAdvice, "undetermined.combination.advice", "add more placements",
         "", "no numbers"},
        {DiagnosisCode::FrameRotationWhat, "undetermined.frame_rotation.what",
         "the orientation of the output frame (3 rotations)", "", "no numbers"},
        {DiagnosisCode::FrameRotationWhy, "undetermined.frame_rotation.why",
         "norm rows, displacement magnitudes and velocities are unchanged when the output frame "
         "is rotated",
         "", "no numbers"},
        {DiagnosisCode::FrameRotationAdvice, "undetermined.frame_rotation.advice",
         "state a fixture prior (orientation rows), or use accelcal static-fit, which fixes the "
         "frame by the upper-triangular convention",
         "", "no numbers"},
        {DiagnosisCode::NormDeformationWhat, "undetermined.norm_deformation.what",
         "norm-preserving deformations of the quadratic terms", "", "no numbers"},
        {DiagnosisCode::NormQuadraticNotDetermined, "norm.quadratic_not_determined",
         "the quadratic model is not determined by gravity norms alone: every static pose lies "
         "on the 1 g surface, an ellipsoid Q(E) = 1 in raw output space, and Q(E) - 1 is itself "
         "a combination of the squared, cross-product, linear and constant regressors. Adding "
         "c*(Q(E) - 1) to any output axis leaves the output at every pose, and so every norm, "
         "unchanged while changing it arbitrarily away from 1 g (and rotations of the quadratic "
         "terms are invisible too), so such a fit is set by noise. Use the linear model, or add "
         "known-orientation rows and slide displacements (accelcal fit) or data at other "
         "magnitudes",
         "",
         "no numbers; why fit --joint (norm rows only) and static-fit refuse the quadratic "
         "model"},
        {DiagnosisCode::NormDeformationAdvice, "undetermined.norm_deformation.advice",
         "use the linear model, or add orientation rows (a fixture prior) or slides", "",
         "no numbers"},
        // thermal-fit's refusals (core/calib/thermal.cpp).
        {DiagnosisCode::ThermalNoTemperature, "thermal.no_temperature",
         "the soak recording has no temperature (no temp_c column): record it from a sensor that "
         "reports its temperature",
         "", "no numbers"},
        {DiagnosisCode::ThermalBadOrder, "thermal.bad_order",
         "the order must be 1, 2 or 3 (or 0 to choose it), not %1", "", "%1: the order asked for"},
        {DiagnosisCode::ThermalNoStillStretches, "thermal.no_still_stretches",
         "the soak recording cannot be read as still stretches: %1", "",
         "%1: why, as the static detection says it (English)"},
        {DiagnosisCode::ThermalTooFewBlocks, "thermal.too_few_blocks",
         "the soak holds only %1 still blocks of %2 s: record the sensor lying still for the "
         "whole warm-up (at least 10 minutes)",
         "", "%1: the still blocks found; %2: a block's length, s"},
        {DiagnosisCode::ThermalSwingTooSmall, "thermal.swing_too_small",
         "the soak's temperature covers only %1 °C (%2–%3 °C); a drift of order %4 needs at "
         "least %5 °C, or its coefficients are set by noise and extrapolate wildly: let the "
         "sensor warm up from cold while it lies still (e.g. after 30 minutes in a refrigerator, "
         "or in a warm box), and record the whole warm-up",
         "",
         "%1: the soak's temperature swing, °C; %2, %3: its lowest and highest temperature, °C; "
         "%4: the drift polynomial's order; %5: the swing that order needs, °C"},
        {DiagnosisCode::ThermalOutsideOperatingRange, "thermal.outside_operating_range",
         "the soak's temperature (%1–%2 °C) is outside %3…%4 °C, the widest operating range of "
         "the supported parts' datasheets: a drift measured there does not describe the part in "
         "use; soak it within its operating range",
         "",
         "%1, %2: the soak's lowest and highest temperature, °C; %3, %4: the widest operating "
         "range, °C"},
        {DiagnosisCode::ThermalReferenceOutsideSoak, "thermal.reference_outside_soak",
         "the reference temperature %1 °C is outside the soak's %2–%3 °C (by more than %4 °C): "
         "the drift would be pinned to zero where it was not measured and extrapolated to the "
         "soak; record a soak that spans the temperature the base calibration was made at, or "
         "give --reference within the soak",
         "",
         "%1: the reference temperature, °C; %2, %3: the soak's lowest and highest temperature, "
         "°C; %4: the margin allowed, °C"},
        {DiagnosisCode::ThermalSensitivityOnePose, "thermal.sensitivity_one_pose",
         "sensitivity drift on axis %1 needs poses in which that axis feels different gravity "
         "(its levels span %2 g over 1 pose): soak the sensor in at least two poses, e.g. with %1 "
         "up and %1 down, or fit the offset drift only",
         "", "%1: the axis (x, y or z); %2: how far its levels span, g"},
        {DiagnosisCode::ThermalSensitivityPoses, "thermal.sensitivity_poses",
         "sensitivity drift on axis %1 needs poses in which that axis feels different gravity "
         "(its levels span %2 g over %3 poses): soak the sensor in at least two poses, e.g. with "
         "%1 up and %1 down, or fit the offset drift only",
         "", "%1: the axis (x, y or z); %2: how far its levels span, g; %3: the poses"},
        {DiagnosisCode::ThermalNotCrossValidated, "thermal.not_cross_validated",
         "the cross-validation could not predict any held-out temperature range (each pose lies "
         "in one narrow range): soak in fewer, longer poses",
         "", "no numbers"},
        {DiagnosisCode::ThermalRankDeficient, "thermal.rank_deficient",
         "the soak does not determine the drift polynomial (rank-deficient)", "", "no numbers"},
        // static-fit: the poses (core/calib/static_intervals.cpp diagnosePoses).
        {DiagnosisCode::PosesCounted, "poses.counted",
         "%1 static poses, %2 distinct orientations (within %3 deg counts as one); the fit with "
         "%4 unknowns needs at least %5.",
         "",
         "%1: the static poses; %2: their distinct orientations; %3: the angle within which two "
         "count as one, degrees; %4: the model's unknowns; %5: the orientations it needs"},
        {DiagnosisCode::PosesPlanar, "poses.planar",
         "%1 All poses lie near one plane (rotations about sensor axis %2, or a cone about it): "
         "the scale, bias and misalignment of that axis are not determined. Add at least %3 "
         "poses with the sensor's %2 axis pointing up or down, or tilted 30 deg or more out of "
         "that plane.",
         "",
         "%1: the count of poses (poses.counted); %2: the sensor axis (X, Y or Z); %3: the poses "
         "to add"},
        {DiagnosisCode::PosesTooFew, "poses.too_few",
         "%1 Add %2 more poses in new orientations (other faces up: +X, -X, +Y, -Y, +Z, -Z, and "
         "tilts of about 45 deg between them), each held still for a few seconds.",
         "", "%1: the count of poses (poses.counted); %2: the poses to add"},
        // static-fit: the gravity-norm fit (core/calib/gravity_norm.cpp).
        {DiagnosisCode::NormRankDeficient, "norm.rank_deficient",
         "the Jacobian at the solution is rank deficient (relative singular value %1): %2", "",
         "%1: the smallest singular value relative to the largest; %2: what the poses are "
         "(poses.*)"},
        {DiagnosisCode::NormPoseSigmaCount, "norm.pose_sigma_count",
         "gravity-norm fit: %1 pose σ for %2 poses", "", "%1: the poses' σ given; %2: the poses"},
        {DiagnosisCode::NormNotConverged, "norm.not_converged",
         "Levenberg-Marquardt did not converge in %1 iterations", "", "%1: the iterations allowed"},
        {DiagnosisCode::NormNotConvergedPlain, "norm.not_converged_plain",
         "the gravity-norm fit did not converge", "", "no numbers"},
        {DiagnosisCode::NormSensitivityOffNominal, "norm.sensitivity_off_nominal",
         "the sensitivity of %1 (T_%1%1 x nominal / g = %2) is %3 % from the nominal %4 %5 per "
         "g (limit %6 %)",
         "",
         "%1: the axis (x, y or z); %2: its sensitivity relative to the nominal; %3: how far "
         "from it, %; %4: the nominal, raw units per g; %5: the raw units; %6: the limit, %"},
        {DiagnosisCode::NormSensitivityOffOwnScale, "norm.sensitivity_off_own_scale",
         "the sensitivity of %1 (T_%1%1 x nominal / g = %2) is %3 % from the poses' own scale, "
         "about %4 %5 per g (limit %6 %)",
         "",
         "%1: the axis (x, y or z); %2: its sensitivity relative to the poses' scale; %3: how "
         "far from it, %; %4: the poses' scale, raw units per g; %5: the raw units; %6: the "
         "limit, %"},
        {DiagnosisCode::NormPoseOutlier, "norm.pose_outlier",
         "pose %1 disagrees with the others: fitted without it, the others agree to %2 m/s^2 (1 "
         "sigma) but predict its norm %3 m/s^2 off (%4 times that, limit %5 times and %6 % of "
         "g); redo that pose, held still, and check that the sensor was not touched during it",
         "",
         "%1: the pose (0-based); %2: how well the others agree, 1σ, m/s²; %3: how far they "
         "predict its norm off, m/s² (signed); %4: that in their σ; %5: the limit, in σ; %6: the "
         "floor, % of g"},
        {DiagnosisCode::NormResidualsLarge, "norm.residuals_large",
         "the gravity-norm residual RMS %1 m/s^2 is %2 % of g (limit %3 %): the poses do not "
         "agree on one calibration; largest residuals: %L; redo those poses, held still, and "
         "check the recording",
         ", ",
         "%1: the residual RMS, m/s²; %2: that in % of g; %3: the limit, % of g; %L: the poses "
         "with the largest residuals (norm.pose_residual_item)"},
        {DiagnosisCode::NormPoseResidualItem, "norm.pose_residual_item", "pose %1 (%2 m/s^2)", "",
         "%1: the pose (0-based); %2: its residual, m/s² (signed)"},
        // static-fit: whether a norm model can be cross-validated (gravity_norm_selection.cpp).
        {DiagnosisCode::CvAdvice, "cv.advice",
         "%1 %2; until then the model selection cannot compare the %3 model with the simpler "
         "ones and uses the best one it can cross-validate.",
         "",
         "%1: why it cannot be cross-validated (cv.fits_not_validated, cv.cannot_fit); %2: what "
         "to add (cv.add_*); %3: the model (bias, scale-bias, linear)"},
        {DiagnosisCode::CvFitsNotValidated, "cv.fits_not_validated",
         "The %1 model (%2 unknowns) fits these %3 poses in %4 distinct orientations but cannot "
         "be cross-validated: each leave-one-out fit keeps %5 poses and needs %6 distinct "
         "orientations, so the poses need %7.",
         "",
         "%1: the model; %2: its unknowns; %3: the poses; %4: their distinct orientations; %5: "
         "the poses each leave-one-out fit keeps; %6: the orientations it needs; %7: the "
         "orientations the poses need"},
        {DiagnosisCode::CvCannotFit, "cv.cannot_fit",
         "The %1 model (%2 unknowns) needs %3 distinct orientations to be fitted and %4 to be "
         "cross-validated; these %5 poses have %6.",
         "",
         "%1: the model; %2: its unknowns; %3: the orientations a fit needs; %4: the "
         "orientations cross-validation needs; %5: the poses; %6: their distinct orientations"},
        {DiagnosisCode::CvAddPlanar, "cv.add_planar",
         "All poses lie near one plane (rotations about sensor axis %1): add %2 more poses with "
         "the sensor's %1 axis pointing up or down, or tilted 30 deg or more out of that plane",
         "", "%1: the sensor axis (X, Y or Z); %2: the poses to add"},
        {DiagnosisCode::CvAddOnePose, "cv.add_one_pose",
         "Add %1 more pose with a new orientation (other faces up: +X, -X, +Y, -Y, +Z, -Z, or "
         "tilts of about 45 deg between them), each held still for a few seconds",
         "", "%1: the poses to add (1)"},
        {DiagnosisCode::CvAddPoses, "cv.add_poses",
         "Add %1 more poses with new orientations (other faces up: +X, -X, +Y, -Y, +Z, -Z, or "
         "tilts of about 45 deg between them), each held still for a few seconds",
         "", "%1: the poses to add"},
        // How the fit chose what it determines (FitResult::notes).
        {DiagnosisCode::FitNoteModelNotDetermined, "note.model_not_determined",
         "%1 model not determined: %2 parameter combination(s) with 1σ above %3 m/s²", "",
         "%1: the model (linear, quadratic, ...); %2: the parameter combinations left "
         "undetermined; %3: the tolerance, m/s²"},
        {DiagnosisCode::FitNoteSpherePinned, "note.sphere_pinned",
         "the '1 g sphere' combination of S and b is pinned by convention: the isotropic part of "
         "S is zero (trace of S = 0 in normalised units); outputs away from 1 g carry that "
         "convention",
         "", "no numbers"},
        {DiagnosisCode::FitNoteStoppedAtLinear, "note.stopped_at_linear",
         "stopped at the linear model: the quadratic terms are not determined", "", "no numbers"},
        {DiagnosisCode::FitNoteMountsStated, "note.mounts_stated",
         "%1 mounts for %2 trials, as the session states: the trials of a mount share its "
         "placement error",
         "", "%1: the mounts; %2: the trials used"},
        {DiagnosisCode::FitNoteMountsInferred, "note.mounts_inferred",
         "%1 mounts for %2 trials, inferred from the recording (the session states none): "
         "consecutive trials in the same placement with no handling between them share one "
         "placement error; state `mount` per trial in the session to override",
         "", "%1: the mounts; %2: the trials used"},
        {DiagnosisCode::FitNoteAllanNoise, "note.allan_noise",
         "noise from the Allan noise model (white-noise density and bias instability), not from "
         "each rest's own sample variance",
         "", "no numbers"},
        {DiagnosisCode::FitNoteResidualsScaled, "note.residuals_scaled",
         "residuals are %1× larger than the noise model predicts (χ²/dof = %2): uncertainties "
         "scaled by √(χ²/dof)",
         "", "%1: √(χ²/dof), how many times larger; %2: χ²/dof"},
        {DiagnosisCode::FitNoteLinearModelError, "note.linear_model_error",
         "the linear model leaves about %1 m/s² of model error: combinations resolved better "
         "than that are fitted",
         "", "%1: the linear model's model error, m/s²"},
        {DiagnosisCode::FitNoteStaticModelError, "note.static_model_error",
         "the static poses disagree with the model by %1 m/s² (1σ) beyond their noise: weighted "
         "accordingly",
         "", "%1: the static model error σ_m, m/s²"},
        {DiagnosisCode::FitNoteNotConverged, "note.not_converged",
         "the fit did NOT converge in %1 iterations", "", "%1: the iterations made"},
        {DiagnosisCode::FitNoteFixtureBeyondChecked, "note.fixture_beyond_checked",
         "the fixture places the sensor to %1° (1σ), beyond the %2° up to which the stated "
         "uncertainty was checked on simulated sessions: a fixture with hard stops (a face "
         "pressed against a bracket places to about 0.3°) makes the calibration more precise",
         "",
         "%1: the fixture precision stated, degrees; %2: the precision up to which U was "
         "checked, degrees"},
        {DiagnosisCode::FitNoteFixtureBeyondCheckedEstimated,
         "note.fixture_beyond_checked_estimated",
         "the fixture places the sensor to %1° (1σ, estimated from the rests), beyond the %2° "
         "up to which the stated uncertainty was checked on simulated sessions: a fixture with "
         "hard stops (a face pressed against a bracket places to about 0.3°) makes the "
         "calibration more precise",
         "",
         "%1: the fixture precision estimated from the rests, degrees; %2: the precision up to "
         "which U was checked, degrees"},
        // fit --joint's notes.
        {DiagnosisCode::JointNoteImpliedPrecision, "note.joint_implied_precision",
         "the static rows' residuals across gravity imply a fixture precision of about %1°, the "
         "stated prior is %2°: check the setting",
         "", "%1: the fixture precision the residuals imply, degrees; %2: the prior, degrees"},
        {DiagnosisCode::JointNoteSummary, "note.joint_summary",
         "joint mode: %1 norm rows (%2 rests + %3 poses), %4 orientation rows with a stated "
         "fixture prior of %5°, %6 slide rows; gravity-norm residual rms %7 m/s²; Gauss–Newton "
         "converged after %8 iteration(s)",
         "",
         "%1: the norm rows; %2: the trials' rests; %3: the extra poses; %4: the orientation "
         "rows; %5: the fixture prior, degrees; %6: the slide rows; %7: the gravity-norm "
         "residual RMS, m/s²; %8: the Gauss–Newton iterations"},
        {DiagnosisCode::JointNoteSummaryNotConverged, "note.joint_summary_not_converged",
         "joint mode: %1 norm rows (%2 rests + %3 poses), %4 orientation rows with a stated "
         "fixture prior of %5°, %6 slide rows; gravity-norm residual rms %7 m/s²; Gauss–Newton "
         "did NOT converge after %8 iteration(s)",
         "",
         "%1: the norm rows; %2: the trials' rests; %3: the extra poses; %4: the orientation "
         "rows; %5: the fixture prior, degrees; %6: the slide rows; %7: the gravity-norm "
         "residual RMS, m/s²; %8: the Gauss–Newton iterations"},
        {DiagnosisCode::JointNoteNotConverged, "note.joint_not_converged",
         "Gauss–Newton did NOT converge: the last iterate is not a calibration", "", "no numbers"},
        // fit --joint's prior-sensitivity study.
        {DiagnosisCode::JointSensitivityWeak, "joint.sensitivity_weak",
         "the result depends weakly on the fixture prior: scaling it by 0.25 to 4 moves the "
         "calibrated output by at most %1 m/s² on the 1 g sphere and no parameter by more than "
         "%2 σ (%3)%4",
         "",
         "%1: the largest change of the output on the 1 g sphere, m/s²; %2: the largest change "
         "of a parameter, in its σ; %3: that parameter's name; %4: what the fit without "
         "orientation rows gives (joint.sensitivity_no_orientation_rows*), or nothing"},
        {DiagnosisCode::JointSensitivityStrong, "joint.sensitivity_strong",
         "the result depends strongly on the fixture prior: scaling it by 0.25 to 4 moves the "
         "calibrated output by at most %1 m/s² on the 1 g sphere and no parameter by more than "
         "%2 σ (%3)%4 — the prior is probably mis-stated: measure the fixture's precision, or "
         "trust the fit only where the norm rows and slides determine it",
         "",
         "%1: the largest change of the output on the 1 g sphere, m/s²; %2: the largest change "
         "of a parameter, in its σ; %3: that parameter's name; %4: what the fit without "
         "orientation rows gives (joint.sensitivity_no_orientation_rows*), or nothing"},
        {DiagnosisCode::JointSensitivityNoOrientationRows, "joint.sensitivity_no_orientation_rows",
         "; without orientation rows: %1 m/s², %2 σ", "",
         "%1: the change of the output on the 1 g sphere without orientation rows, m/s²; %2: the "
         "largest change of a parameter, in its σ"},
        {DiagnosisCode::JointSensitivityNoOrientationRowsUndetermined,
         "joint.sensitivity_no_orientation_rows_undetermined",
         "; without orientation rows the fit is not determined", "", "no numbers"},
        // Why no expanded uncertainty can be stated (core/calib/expanded_uncertainty.cpp).
        {DiagnosisCode::UncertaintyFitNotDetermined, "uncertainty.fit_not_determined",
         "the fit is not determined", "", "no numbers"},
        {DiagnosisCode::UncertaintyFitNotDeterminedBecause,
         "uncertainty.fit_not_determined_because", "the fit is not determined: %1", "",
         "%1: why (the fit's refusal, fit.*)"},
        {DiagnosisCode::UncertaintyNotFinite, "uncertainty.not_finite",
         "the fit's parameters or their covariance are not finite", "", "no numbers"},
        {DiagnosisCode::UncertaintyUnseenCombination, "uncertainty.unseen_combination",
         "a combination of the %1 model's parameters is not seen by the data at all (its "
         "information is zero): its uncertainty is unbounded",
         "", "%1: the model (linear, quadratic, ...)"},
        {DiagnosisCode::UncertaintyNotInvertible, "uncertainty.not_invertible",
         "the fitted model cannot be inverted at 1 g along (%1, %2, %3): its calibrated output "
         "does not reach there",
         "", "%1, %2, %3: the direction's x, y and z components, g"},
        {DiagnosisCode::UncertaintyNotInvertibleInRange, "uncertainty.not_invertible_in_range",
         "the fitted model cannot be inverted at %1 g, within the session's range", "",
         "%1: the magnitude, g"},
        // thermal-fit's notes (core/calib/thermal.cpp, adapters/usecase/thermal_fit.cpp).
        {DiagnosisCode::ThermalNoteOrderCv, "thermal.note_order_cv",
         "order %1: cross-validated RMS %2 mg", "",
         "%1: the drift polynomial's order; %2: its cross-validated RMS, mg"},
        {DiagnosisCode::ThermalNoteOrderCvChosen, "thermal.note_order_cv_chosen",
         "order %1: cross-validated RMS %2 mg (chosen)", "",
         "%1: the drift polynomial's order (the one chosen); %2: its cross-validated RMS, mg"},
        {DiagnosisCode::ThermalNoteShortStretches, "thermal.note_short_stretches",
         "%1 still stretch(es) shorter than two blocks were left out", "",
         "%1: the still stretches left out"},
        {DiagnosisCode::ThermalNoteReferenceFromBase, "thermal.note_reference_from_base",
         "reference temperature %1 °C: the mean of the base calibration's rests, where it holds",
         "", "%1: the reference temperature, °C"},
        {DiagnosisCode::ThermalNoteReferenceSoakMean, "thermal.note_reference_soak_mean",
         "the base calibration does not record its temperature: the reference is the soak's "
         "mean temperature, so the compensation is right only if the calibration was made there",
         "", "no numbers"},
    };
    return codes;
}

const std::vector<std::string> &diagnosisWords()
{
    // describe(ModelVariant) (core/calib/estimator.cpp), toString(NormModel)
    // (core/calib/gravity_norm.cpp) and the raw units' default; a test checks they agree.
    static const std::vector<std::string> words = {
        "linear", "quadratic", "quadratic (1 g sphere pinned)", "bias", "scale-bias", "counts",
        // The kinds of file an InputError names (InputFile's `what`).
        "samples file", "JSON file", "calibration file", "calibration index"};
    return words;
}

const DiagnosisInfo &diagnosisInfo(DiagnosisCode code)
{
    const auto &codes = diagnosisCodes();
    const auto i = static_cast<std::size_t>(code);
    if (i >= codes.size() || codes[i].code != code)
        throw std::logic_error("diagnosisCodes() is not in DiagnosisCode order");
    return codes[i];
}

std::string Diagnosis::english() const
{
    const DiagnosisInfo &info = diagnosisInfo(code);
    std::string out;
    for (const char *p = info.english; *p; ++p) {
        if (p[0] == '%' && p[1] == 'L') {
            out += englishJoined(items, info.join);
            ++p;
        } else if (p[0] == '%' && p[1] >= '1' && p[1] <= '9') {
            const auto k = static_cast<std::size_t>(p[1] - '1');
            out += k < args.size() ? args[k].english() : std::string("?");
            ++p;
        } else {
            out += *p;
        }
    }
    return out;
}

std::ostream &operator<<(std::ostream &os, const Diagnosis &d)
{
    return os << d.english();
}

std::string englishJoined(const std::vector<Diagnosis> &parts, const char *separator)
{
    std::string out;
    for (const Diagnosis &d : parts)
        out += (out.empty() ? "" : separator) + d.english();
    return out;
}

} // namespace accelcal
