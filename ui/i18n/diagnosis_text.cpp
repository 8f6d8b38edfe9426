#include "ui/i18n/diagnosis_text.h"

#include "ui/i18n/language.h"

#include <QCoreApplication>
#include <QLocale>

#include <cmath>

namespace accelcal::ui {

namespace {

/// The tr() context of the diagnoses ("DiagnosisText" in the .ts files); each sentence carries a
/// comment for the translator saying what its numbers are.
class DiagnosisText
{
    Q_DECLARE_TR_FUNCTIONS(DiagnosisText)
public:
    static QString sentence(DiagnosisCode code)
    {
        switch (code) {
        case DiagnosisCode::None:
            return {};
        case DiagnosisCode::SegmentTooFewSamples:
            //: why a trial was rejected. %1: the samples in the trial's window
            return tr("the window holds only %1 samples");
        case DiagnosisCode::SegmentNotStill:
            //: why a static trial was rejected. %1, %2: when the motion starts and ends, s
            return tr("not still: motion at t = %1–%2 s (a static trial must be still "
                      "throughout)");
        case DiagnosisCode::SegmentNoMotion:
            //: why a slide was rejected. %1, %2: the trial's window, s; %3: the largest
            //: deviation of the mean, σ; %4: its χ²; %5: the χ² that detects motion; %6: the
            //: variance factor that detects motion
            return tr("no motion found between t = %1 and %2 s: the mean never leaves the rest "
                      "mean by more than %3σ (χ² %4 of %5 needed) and the variance never rises "
                      "above %6× the rest noise");
        case DiagnosisCode::SegmentTwoBursts:
            //: why a slide was rejected. %1, %2: when the first burst starts and ends, s; %3,
            //: %4: the second's, s
            return tr("two separate motion bursts, at t = %1–%2 s and %3–%4 s: one slide per "
                      "trial");
        case DiagnosisCode::SegmentMotionAtStart:
            //: why a slide was rejected. %1: the window's start, s
            return tr("the motion touches the start of the window (t = %1 s): the trial must "
                      "begin at rest");
        case DiagnosisCode::SegmentMotionAtEnd:
            //: why a slide was rejected. %1: the window's end, s
            return tr("the motion touches the end of the window (t = %1 s): the trial must end "
                      "at rest");
        case DiagnosisCode::SegmentNoRestBefore:
            //: why a slide was rejected. %1: the stillness before the slide, s; %2: when the
            //: slide starts, s; %3: the stillness needed, s
            return tr("no rest before the slide: only %1 s of stillness before t = %2 s (at "
                      "least %3 s needed)");
        case DiagnosisCode::SegmentNoRestAfter:
            //: why a slide was rejected. %1: the stillness after the slide, s; %2: when the
            //: slide ends, s; %3: the stillness needed, s
            return tr("no rest after the slide: only %1 s of stillness after t = %2 s (at least "
                      "%3 s needed)");
        case DiagnosisCode::PlanFaceHold:
            //: a planned trial's instruction. %1: the fixture face up (+x … −z)
            return tr("fixture face %1 up: hold still");
        case DiagnosisCode::PlanFaceSlide:
            //: a planned trial's instruction. %1: the fixture face up; %2: the fixture axis
            //: along the rail
            return tr("fixture face %1 up, axis %2 along the rail");
        case DiagnosisCode::PlanWedgeSlideLeft:
            //: a planned slide on the 45° wedge. %1: the fixture face on the wedge; %2: the
            //: fixture axis along the rail
            return tr("45° wedge, fixture face %1 on the wedge, axis %2 along the rail, leaning "
                      "left");
        case DiagnosisCode::PlanWedgeSlideRight:
            //: a planned slide on the 45° wedge. %1: the fixture face on the wedge; %2: the
            //: fixture axis along the rail
            return tr("45° wedge, fixture face %1 on the wedge, axis %2 along the rail, leaning "
                      "right");
        case DiagnosisCode::PlanWedgeSlideForward:
            //: a candidate slide on the 45° wedge. %1: the fixture face on the wedge; %2: the
            //: fixture axis along the rail
            return tr("45° wedge, fixture face %1 on the wedge, axis %2 along the rail, wedge "
                      "leaning forward");
        case DiagnosisCode::PlanWedgeSlideSideways:
            //: a candidate slide on the 45° wedge. %1: the fixture face on the wedge; %2: the
            //: fixture axis along the rail
            return tr("45° wedge, fixture face %1 on the wedge, axis %2 along the rail, wedge "
                      "leaning sideways");
        case DiagnosisCode::PlanWedgeHoldForward:
            //: a planned static hold on the 45° wedge. %1: the fixture face on the wedge; %2:
            //: the fixture axis along the rail
            return tr("45° wedge leaning forward, fixture face %1 on the wedge, axis %2 along the "
                      "rail: hold still");
        case DiagnosisCode::PlanWedgeHoldBackward:
            //: a planned static hold on the 45° wedge. %1: the fixture face on the wedge; %2:
            //: the fixture axis along the rail
            return tr("45° wedge leaning backward, fixture face %1 on the wedge, axis %2 along "
                      "the rail: hold still");
        case DiagnosisCode::PlanWedgeHoldSideways:
            //: a planned static hold on the 45° wedge. %1: the fixture face on the wedge; %2:
            //: the fixture axis along the rail
            return tr("45° wedge leaning sideways, fixture face %1 on the wedge, axis %2 along "
                      "the rail: hold still");
        case DiagnosisCode::PlanBriskPush:
            //: a fast slide (the dynamic plan). %1: the slide's instruction (the sentences above)
            return tr("%1, a brisk push");
        case DiagnosisCode::PlanAsRecorded:
            //: a resumed trial's instruction when its placement is a rotation matrix
            return tr("as recorded");
        case DiagnosisCode::SamplesTornLastLine:
            //: a note on a recording. %1: the file and line (file:line)
            return tr("%1: the last line has no line end (a torn write?) and was ignored");
        case DiagnosisCode::SamplesDeviceCommentUnread:
            //: a note on a recording. %1: the file and line (file:line); %2: why (the parser's
            //: words, in English)
            return tr("%1: the device comment could not be read (%2) and was ignored");
        case DiagnosisCode::SessionWindowClippedFirst:
            //: a note on a session. %1: the trial's id (quoted); %2: the window end given, s;
            //: %3: the first sample's t, s
            return tr("trial %1: window end %2 s clipped to the recording's first sample at %3 s");
        case DiagnosisCode::SessionWindowClippedLast:
            //: a note on a session. %1: the trial's id (quoted); %2: the window end given, s;
            //: %3: the last sample's t, s
            return tr("trial %1: window end %2 s clipped to the recording's last sample at %3 s");
        case DiagnosisCode::StaticRestNotWhite:
            //: a note of the static detection. %1: the 99th percentile of the rest's window
            //: variance over its median
            return tr("the initial rest varies far more than white noise would (q99/median = "
                      "%1): was the sensor really still? Check the initial-rest duration");
        case DiagnosisCode::StaticRestNoNoise:
            //: a note of the static detection; no numbers
            return tr("the initial rest shows no noise at all: the threshold uses the numerical "
                      "floor of the rolling variance instead");
        case DiagnosisCode::StaticMotionInRest:
            //: a note of the static detection. %1: the longest still part's duration, s
            return tr("motion inside the initial rest: its longest still part (%1 s) is used");
        case DiagnosisCode::DatasheetTSingular:
            //: why the datasheet figures are not available; no numbers
            return tr("T is singular: the model does not invert");
        case DiagnosisCode::DatasheetNoZeroReading:
            //: why the datasheet figures are not available; no numbers
            return tr("no raw reading gives zero specific force (the model does not invert near "
                      "0 g)");
        case DiagnosisCode::DatasheetZeroDiagonal:
            //: why the datasheet figures are not available; no numbers
            return tr("the model's sensitivity matrix has a zero diagonal entry");
        case DiagnosisCode::DatasheetNotPropagated:
            //: why the datasheet figures are not available; no numbers
            return tr("the figures' uncertainty could not be propagated (the model does not "
                      "invert near its fitted value)");
        case DiagnosisCode::DatasheetAsRecorded:
            //: why the datasheet figures are not available, as an older coefficients file
            //: recorded it. %1: that text (English)
            return tr("%1 (as the file recorded it)");
        case DiagnosisCode::FileIsSocket:
            //: why a file cannot be read. %1: the kind of file expected (samples file, …)
            return tr("is a socket, not a %1");
        case DiagnosisCode::FileCannotOpen:
            //: why a file cannot be read. %1: the kind of file expected; %2: the system's
            //: reason (English)
            return tr("cannot open the %1 for reading (%2)");
        case DiagnosisCode::FileCannotRead:
            //: why a file cannot be read. %1: the kind of file expected; %2: the system's
            //: reason (English)
            return tr("cannot read the %1 (%2)");
        case DiagnosisCode::FileIsFolder:
            //: why a file cannot be read. %1: the kind of file expected
            return tr("is a folder, not a %1");
        case DiagnosisCode::FileFifoSilent:
            //: why a file cannot be read. %1: how long it was waited for, s
            return tr("is a FIFO that no program wrote to in %1 s: nothing to read (start the "
                      "program that writes it first)");
        case DiagnosisCode::FileReadError:
            //: why a file cannot be read. %1: the kind of file expected; %2: the system's
            //: reason (English)
            return tr("read error: the %1 could not be read completely (%2)");
        case DiagnosisCode::FileTooLarge:
            //: why a file cannot be read. %1: the largest such file, MB; %2: the kind of file
            //: expected
            return tr("is larger than %1 MB: this is not a %2");
        case DiagnosisCode::JsonMalformed:
            //: why a JSON file cannot be read. %1: the JSON parser's reason (English)
            return tr("malformed JSON: %1");
        case DiagnosisCode::JsonNotObject:
            //: why a JSON file cannot be read; no numbers
            return tr("expected a JSON object at the top level");
        case DiagnosisCode::SamplesEmpty:
            //: why a recording cannot be read; no numbers
            return tr("no header and no samples: the file is empty");
        case DiagnosisCode::SamplesHeaderOnly:
            //: why a recording cannot be read; no numbers
            return tr("the file has a header but no samples");
        case DiagnosisCode::SamplesTimeRepeats:
            //: why a recording cannot be read. %1: the sample's t, s; %2: the previous
            //: sample's t, s; %3: the previous sample's line
            return tr("t = %1 repeats the previous sample's t = %2 (line %3): t must be strictly "
                      "increasing");
        case DiagnosisCode::SamplesTimeGoesBack:
            //: why a recording cannot be read. %1: the sample's t, s; %2: the previous
            //: sample's t, s; %3: the previous sample's line
            return tr("t = %1 goes back before the previous sample's t = %2 (line %3): t must be "
                      "strictly increasing");
        case DiagnosisCode::SamplesLineTooLong:
            //: why a recording cannot be read. %1, %2: the longest line allowed, bytes (the
            //: same number twice)
            return tr("a line longer than %1 bytes: this is not a samples file (a samples line "
                      "is under 200 bytes, a comment under %2)");
        case DiagnosisCode::SamplesColumnCount:
            //: a bad line of a recording. %1: the columns a line needs; %2: their names
            //: (t,ex,ey,ez); %3: the fields found
            return tr("expected %1 columns (%2), found %3");
        case DiagnosisCode::SamplesValueOutOfRange:
            //: a bad line of a recording. %1: the column's name; %2: the field (quoted)
            return tr("column %1: value %2 is out of range");
        case DiagnosisCode::SamplesNotANumber:
            //: a bad line of a recording. %1: the column's name; %2: the field (quoted)
            return tr("column %1: %2 is not a number");
        case DiagnosisCode::SamplesValueNaN:
            //: a bad line of a recording. %1: the column's name
            return tr("column %1: value is NaN, which no sensor reports");
        case DiagnosisCode::SamplesValueInfinite:
            //: a bad line of a recording. %1: the column's name
            return tr("column %1: value is infinite, which no sensor reports");
        case DiagnosisCode::SamplesValueBeyondRange:
            //: a bad line of a recording. %1: the column's name; %2: the value; %3: the largest
            //: a sensor reports
            return tr("column %1: value %2 is beyond ±%3, which no sensor reports");
        case DiagnosisCode::SamplesTemperatureImplausible:
            //: a bad line of a recording. %1: the column's name (temp_c); %2: the value, °C;
            //: %3, %4: the range an accelerometer reports, °C
            return tr("column %1: %2 °C is outside %3…%4 °C, which no accelerometer reports (a "
                      "wrong column, or a raw register not converted to °C?)");
        case DiagnosisCode::SamplesMixedSeparators:
            //: a bad line of a recording; no numbers
            return tr("mixed separators: commas in a whitespace-separated file");
        case DiagnosisCode::SamplesTrailingComma:
            //: a bad line of a recording; no numbers
            return tr("trailing comma after the last column");
        case DiagnosisCode::SamplesCommaExpected:
            //: a bad line of a recording. %1: the column's name
            return tr("expected a comma after column %1");
        case DiagnosisCode::SamplesBadHeader:
            //: a recording's bad header. %1: the header expected (t,ex,ey,ez); %2: the line
            //: found (quoted)
            return tr("expected the header “%1”, found %2");
        case DiagnosisCode::SamplesHeaderTooWide:
            //: a recording's bad header. %1: the header expected (t,ex,ey,ez)
            return tr("the header has more than the 4 columns %1");
        case DiagnosisCode::SamplesHeaderTooWideOptional:
            //: a recording's bad header. %1: the header expected (t,ex,ey,ez); %2: the optional
            //: fifth column (temp_c)
            return tr("the header has more than the 4 columns %1 and the optional %2");
        case DiagnosisCode::TrialsRejected:
            //: %1: trials rejected; %2: trials in the session
            return tr("%1 of %2 trials were rejected: the rest were too few to trust");
        case DiagnosisCode::TrialsDisagree:
            //: %1: χ²/dof of the fit; %2: the largest expected
            return tr("the trials disagree with each other: χ²/dof = %1 (at most %2 expected) "
                      "after weighting by noise, placement precision and model error");
        case DiagnosisCode::SensitivityOffNominal:
            //: %1: the axis (x, y or z); %2: its sensitivity, raw units per g; %3: its deviation
            //: from the nominal, % (signed); %4: the nominal, raw units per g
            return tr("the %1 sensitivity is %2 units per g, %3 % from the nominal %4: no part is "
                      "that far off its datasheet (a wrong range setting, wrong caliper readings "
                      "or wrong placements)");
        case DiagnosisCode::RestsDisagree:
            //: %1: RMS of the static residuals, m/s²; %2: the limit, % of g
            return tr("the rests disagree with the fitted model by %1 m/s² RMS (more than %2 % of "
                      "g): placements entered wrongly, or the fixture moved during a rest");
        case DiagnosisCode::ModelErrorLarge:
            //: %1: the static model error, m/s²; %2: the limit, % of g
            return tr("the rests disagree with the model by %1 m/s² (1σ) beyond their noise "
                      "(more than %2 % of g)");
        case DiagnosisCode::PlacementsAtBound:
            //: %1: the upper limit of the estimated fixture precision, degrees
            return tr("the placements disagree with the rests by more than a fixture allows "
                      "(estimated precision ran into its %1° limit)");
        case DiagnosisCode::SlidesPullAway:
            //: %1: the largest change on the 1 g sphere, m/s²; %2: the largest expected, m/s²
            return tr("the slides pull the fit %1 m/s² away from what the rests alone say (at "
                      "most %2 m/s² expected): the caliper readings or the slides' placements "
                      "disagree with gravity");
        case DiagnosisCode::NotConverged:
            //: %1: the iterations made
            return tr("the fit did not converge in %1 iterations");
        case DiagnosisCode::AdviceCheckSession:
            //: advice after the reasons; no numbers
            return tr("check that the session's placements and caliper readings belong to this "
                      "recording");
        case DiagnosisCode::AdviceRedoTrials:
            //: %L: the trials, worst first, each "id (residual σ)"
            return tr("the trials that disagree most are %L: redo them");
        case DiagnosisCode::RedoTrialItem:
            //: %1: the trial's id; %2: its normalised residual, σ
            return tr("%1 (%2σ)");
        case DiagnosisCode::AdviceNoSingleTrial:
            //: %1: the threshold above which a trial is flagged, σ
            return tr("no single trial disagrees by more than %1σ");
        case DiagnosisCode::AdviceForce:
            //: the last advice: the expert's way out; no numbers
            return tr("“Export anyway (not a valid calibration)” on the export page writes it "
                      "anyway, marked as not a valid calibration");
        case DiagnosisCode::FixturePriorBelow:
            //: %1: the fixture precision stated, degrees; %2: the plain fit's estimate,
            //: degrees; %3, %4: its 2σ range, degrees; %5: the mounts; %6: the precision to
            //: refit with, degrees
            return tr("the stated fixture precision, %1°, is below the %2° that the plain fit "
                      "estimates from these rests (%3–%4°, 2σ, from %5 mounts): the stated "
                      "precision is what is wrong, not the trials; refit with a fixture "
                      "precision of %6°");
        case DiagnosisCode::FixturePriorAbove:
            //: %1: the fixture precision stated, degrees; %2: the plain fit's estimate,
            //: degrees; %3, %4: its 2σ range, degrees; %5: the mounts; %6: the precision to
            //: refit with, degrees
            return tr("the stated fixture precision, %1°, is above the %2° that the plain fit "
                      "estimates from these rests (%3–%4°, 2σ, from %5 mounts): the stated "
                      "precision is what is wrong, not the trials; refit with a fixture "
                      "precision of %6°");
        case DiagnosisCode::PrecisionUnchecked:
            //: %1: the target U, mg; %2: why the uncertainty could not be stated
            return tr("the precision target of %1 mg cannot be checked: %2");
        case DiagnosisCode::PrecisionShortfall:
            //: %1: the coverage factor k; %2: the U reached, mg; %3: the axis (x, y or z); %4:
            //: the target, mg; %L: the ways to reach it, joined by "; "
            return tr("precision target not reached: U (k = %1) = %2 mg, worst at 1 g (%3 axis), "
                      "above the %4 mg asked for (Target U). To reach it: %L");
        case DiagnosisCode::MoreMounts:
            //: %1: the mounts needed; %2: the mounts made
            return tr("about %1 mounts in all (now %2) of the kinds already made, as U falls with "
                      "1/√mounts");
        case DiagnosisCode::BetterFixture:
            //: %1: the fixture precision needed, degrees; %2: the fixture's now, degrees; %3:
            //: its share of u_c², %
            return tr("or, on the same trials, a fixture that places to %1° (now %2°: %3 % of "
                      "u_c²)");
        case DiagnosisCode::FixtureCannotReach:
            //: %1: the fixture's share of u_c², %
            return tr("a better fixture alone cannot reach it (the fixture is %1 % of u_c²)");
        case DiagnosisCode::ModelNotDetermined:
            //: why nothing can be exported. %1: the model's name (linear, quadratic, …); %2:
            //: the first combination the trials leave undetermined; %3: what to add for it
            return tr("the %1 model is not determined by these trials: %2 (%3)");
        case DiagnosisCode::ModelNotDeterminedCoarseFixture:
            //: %1: why the model is not determined (the sentence above); %2: the fixture
            //: precision given, degrees
            return tr("%1; but with the fixture precision given, %2°, more placements help only "
                      "slowly (U falls with 1/√mounts): a fixture with hard stops (about 0.3°) "
                      "helps more");
        case DiagnosisCode::TooFewUsableTrials:
            //: %1: the trials that could be used; %2: the trials in the session
            return tr("only %1 usable trial(s) of %2: nothing can be determined");
        case DiagnosisCode::JointModelNotDetermined:
            //: joint mode. %1: the model's name (linear, quadratic, …); %2: the parameter
            //: combinations left undetermined; %3: the tolerance, m/s²
            return tr("the %1 model is not determined: %2 combination(s) with 1σ above %3 m/s²");
        case DiagnosisCode::SphereWhat:
            //: a parameter combination left undetermined; %1: the output axes (“x, y, z”)
            return tr("S·E2 + b: the “1 g sphere” combination of outputs %1");
        case DiagnosisCode::SphereWhy:
            //: why the 1 g sphere combination is undetermined; no numbers
            return tr("every static pose sits on the 1 g surface, where Ex²+Ey²+Ez² is nearly "
                      "constant, so adding c·(Ex²+Ey²+Ez²) and subtracting c from b changes "
                      "nothing there; rail slides (a few per cent of g, perpendicular to "
                      "gravity) see it only faintly");
        case DiagnosisCode::SphereAdvice:
            //: what to add for the 1 g sphere combination; no numbers
            return tr("add data at other magnitudes: faster slides (≈0.3 g) or the table's "
                      "rotation experiments");
        case DiagnosisCode::CrossTermsWhat:
            //: a parameter combination left undetermined: the matrix A; no numbers
            return tr("A (cross-product terms)");
        case DiagnosisCode::CrossTermsWhy:
            //: why the cross-product terms are undetermined; no numbers
            return tr("no static pose has gravity shared between two fixture axes, so Ex·Ey, "
                      "Ey·Ez and Ez·Ex never differ from zero enough to be told apart");
        case DiagnosisCode::CrossTermsAdvice:
            //: what to add for the cross-product terms; no numbers
            return tr("add tilted poses on the 45° wedge (gravity split between two axes)");
        case DiagnosisCode::ScaleBiasWhat:
            //: a parameter combination left undetermined: the matrix T and the bias b
            return tr("T and b (scale, misalignment and bias)");
        case DiagnosisCode::ScaleBiasWhy:
            //: why scale and bias are undetermined; no numbers
            return tr("gravity was seen along too few fixture directions to separate the scale of "
                      "each axis from its bias");
        case DiagnosisCode::ScaleBiasAdvice:
            //: what to add for scale and bias; no numbers
            return tr("add placements with other faces up (each of ±x, ±y, ±z once)");
        case DiagnosisCode::QuadraticTermsWhat:
            //: a parameter combination left undetermined: the matrix S
            return tr("S (quadratic terms)");
        case DiagnosisCode::QuadraticTermsWhy:
            //: why the quadratic terms are undetermined; no numbers
            return tr("the poses do not separate the squares Ex², Ey², Ez² from the linear terms");
        case DiagnosisCode::QuadraticTermsAdvice:
            //: what to add for the quadratic terms; no numbers
            return tr("add the opposite faces (−x, −y, −z up) and wedge poses");
        case DiagnosisCode::CombinationWhat:
            //: a parameter combination left undetermined, not one of the named ones
            return tr("a combination of the parameters");
        case DiagnosisCode::CombinationWhy:
            //: why that combination is undetermined; no numbers
            return tr("the trials do not constrain it");
        case DiagnosisCode::CombinationAdvice:
            //: what to add for it; no numbers
            return tr("add more placements");
        case DiagnosisCode::FrameRotationWhat:
            //: joint mode: left undetermined without a fixture prior; no numbers
            return tr("the orientation of the output frame (3 rotations)");
        case DiagnosisCode::FrameRotationWhy:
            //: why the frame's orientation is undetermined; no numbers
            return tr("norm rows, displacement magnitudes and velocities are unchanged when the "
                      "output frame is rotated");
        case DiagnosisCode::FrameRotationAdvice:
            //: what to do about the frame's orientation; no numbers
            return tr("state a fixture prior (orientation rows), or use the gravity-norm fit of "
                      "the Static calibration tab, which fixes the frame by the upper-triangular "
                      "convention");
        case DiagnosisCode::NormDeformationWhat:
            //: joint mode with norm rows only: left undetermined in the quadratic model
            return tr("norm-preserving deformations of the quadratic terms");
        case DiagnosisCode::NormQuadraticNotDetermined:
            //: why gravity norms alone cannot determine the quadratic model; no numbers
            return tr("the quadratic model is not determined by gravity norms alone: every static "
                      "pose lies on the 1 g surface, an ellipsoid Q(E) = 1 in raw output space, "
                      "and Q(E) − 1 is itself a combination of the squared, cross-product, "
                      "linear and constant regressors. Adding c·(Q(E) − 1) to any output axis "
                      "leaves the output at every pose, and so every norm, unchanged while "
                      "changing it arbitrarily away from 1 g (and rotations of the quadratic "
                      "terms are invisible too), so such a fit is set by noise. Use the linear "
                      "model, or add known-orientation rows and slide displacements (the "
                      "calibration wizard) or data at other magnitudes");
        case DiagnosisCode::NormDeformationAdvice:
            //: what to do about them; no numbers
            return tr("use the linear model, or add orientation rows (a fixture prior) or "
                      "slides");
        case DiagnosisCode::ThermalNoTemperature:
            //: why the thermal fit is refused; no numbers
            return tr("the soak recording has no temperature (no temp_c column): record it from "
                      "a sensor that reports its temperature");
        case DiagnosisCode::ThermalBadOrder:
            //: %1: the order of the drift polynomial asked for
            return tr("the order must be 1, 2 or 3 (or 0 to choose it), not %1");
        case DiagnosisCode::ThermalNoStillStretches:
            //: %1: why, as the static detection says it (in English)
            return tr("the soak recording cannot be read as still stretches: %1");
        case DiagnosisCode::ThermalTooFewBlocks:
            //: %1: the still blocks found; %2: a block's length, s
            return tr("the soak holds only %1 still blocks of %2 s: record the sensor lying still "
                      "for the whole warm-up (at least 10 minutes)");
        case DiagnosisCode::ThermalSwingTooSmall:
            //: %1: the soak's temperature swing, °C; %2, %3: its lowest and highest
            //: temperature, °C; %4: the drift polynomial's order; %5: the swing that order
            //: needs, °C
            return tr("the soak's temperature covers only %1 °C (%2–%3 °C); a drift of order %4 "
                      "needs at least %5 °C, or its coefficients are set by noise and extrapolate "
                      "wildly: let the sensor warm up from cold while it lies still (e.g. after "
                      "30 minutes in a refrigerator, or in a warm box), and record the whole "
                      "warm-up");
        case DiagnosisCode::ThermalOutsideOperatingRange:
            //: %1, %2: the soak's lowest and highest temperature, °C; %3, %4: the widest
            //: operating range of the supported parts, °C
            return tr("the soak's temperature (%1–%2 °C) is outside %3…%4 °C, the widest "
                      "operating range of the supported parts' datasheets: a drift measured "
                      "there does not describe the part in use; soak it within its operating "
                      "range");
        case DiagnosisCode::ThermalReferenceOutsideSoak:
            //: %1: the reference temperature (the base calibration's), °C; %2, %3: the soak's
            //: lowest and highest temperature, °C; %4: the margin allowed, °C
            return tr("the reference temperature %1 °C is outside the soak's %2–%3 °C (by more "
                      "than %4 °C): the drift would be pinned to zero where it was not measured "
                      "and extrapolated to the soak; record a soak that spans the temperature "
                      "the base calibration was made at");
        case DiagnosisCode::ThermalSensitivityOnePose:
            //: %1: the axis (x, y or z), three times; %2: how far its levels span, g
            return tr("sensitivity drift on axis %1 needs poses in which that axis feels "
                      "different gravity (its levels span %2 g over 1 pose): soak the sensor in "
                      "at least two poses, e.g. with %1 up and %1 down, or fit the offset drift "
                      "only");
        case DiagnosisCode::ThermalSensitivityPoses:
            //: %1: the axis (x, y or z), three times; %2: how far its levels span, g; %3: the
            //: poses
            return tr("sensitivity drift on axis %1 needs poses in which that axis feels "
                      "different gravity (its levels span %2 g over %3 poses): soak the sensor "
                      "in at least two poses, e.g. with %1 up and %1 down, or fit the offset "
                      "drift only");
        case DiagnosisCode::ThermalNotCrossValidated:
            //: why the thermal fit is refused; no numbers
            return tr("the cross-validation could not predict any held-out temperature range "
                      "(each pose lies in one narrow range): soak in fewer, longer poses");
        case DiagnosisCode::ThermalRankDeficient:
            //: why the thermal fit is refused; no numbers
            return tr("the soak does not determine the drift polynomial (rank-deficient)");
        case DiagnosisCode::PosesCounted:
            //: static poses. %1: the poses; %2: their distinct orientations; %3: the angle
            //: within which two count as one, degrees; %4: the model's unknowns; %5: the
            //: orientations it needs
            return tr("%1 static poses, %2 distinct orientations (within %3° counts as one); the "
                      "fit with %4 unknowns needs at least %5.");
        case DiagnosisCode::PosesPlanar:
            //: %1: the sentence above (how many poses); %2: the sensor axis (X, Y or Z), twice;
            //: %3: the poses to add
            return tr("%1 All poses lie near one plane (rotations about sensor axis %2, or a cone "
                      "about it): the scale, bias and misalignment of that axis are not "
                      "determined. Add at least %3 poses with the sensor's %2 axis pointing up or "
                      "down, or tilted 30° or more out of that plane.");
        case DiagnosisCode::PosesTooFew:
            //: %1: the sentence above (how many poses); %2: the poses to add
            return tr("%1 Add %2 more poses in new orientations (other faces up: +X, −X, +Y, −Y, "
                      "+Z, −Z, and tilts of about 45° between them), each held still for a few "
                      "seconds.");
        case DiagnosisCode::NormRankDeficient:
            //: %1: the smallest singular value relative to the largest; %2: what the poses are
            //: (how many, what to add)
            return tr("the fit is not determined at its solution (relative singular value %1): "
                      "%2");
        case DiagnosisCode::NormPoseSigmaCount:
            //: %1: the poses' σ given; %2: the poses
            return tr("gravity-norm fit: %1 pose σ for %2 poses");
        case DiagnosisCode::NormNotConverged:
            //: %1: the iterations allowed
            return tr("the gravity-norm fit did not converge in %1 iterations");
        case DiagnosisCode::NormNotConvergedPlain:
            //: no numbers
            return tr("the gravity-norm fit did not converge");
        case DiagnosisCode::NormSensitivityOffNominal:
            //: %1: the axis (x, y or z), three times; %2: its sensitivity relative to the
            //: nominal; %3: how far from it, %; %4: the nominal, raw units per g; %5: the raw
            //: units; %6: the limit, %
            return tr("the sensitivity of %1 (T_%1%1 × nominal / g = %2) is %3 % from the nominal "
                      "%4 %5 per g (limit %6 %)");
        case DiagnosisCode::NormSensitivityOffOwnScale:
            //: %1: the axis (x, y or z), three times; %2: its sensitivity relative to the poses'
            //: own scale; %3: how far from it, %; %4: the poses' scale, raw units per g; %5:
            //: the raw units; %6: the limit, %
            return tr("the sensitivity of %1 (T_%1%1 × nominal / g = %2) is %3 % from the poses' "
                      "own scale, about %4 %5 per g (limit %6 %)");
        case DiagnosisCode::NormPoseOutlier:
            //: %1: the pose (0-based, as in the table); %2: how well the others agree, 1σ,
            //: m/s²; %3: how far they predict its norm off, m/s² (signed); %4: that in their
            //: σ; %5: the limit, in σ; %6: the floor, % of g
            return tr("pose %1 disagrees with the others: fitted without it, the others agree to "
                      "%2 m/s² (1σ) but predict its norm %3 m/s² off (%4 times that, limit %5 "
                      "times and %6 % of g); redo that pose, held still, and check that the "
                      "sensor was not touched during it");
        case DiagnosisCode::NormResidualsLarge:
            //: %1: the residual RMS, m/s²; %2: that in % of g; %3: the limit, % of g; %L: the
            //: poses with the largest residuals, each “pose N (r m/s²)”
            return tr("the gravity-norm residual RMS %1 m/s² is %2 % of g (limit %3 %): the poses "
                      "do not agree on one calibration; largest residuals: %L; redo those poses, "
                      "held still, and check the recording");
        case DiagnosisCode::NormPoseResidualItem:
            //: %1: the pose (0-based, as in the table); %2: its residual, m/s² (signed)
            return tr("pose %1 (%2 m/s²)");
        case DiagnosisCode::CvAdvice:
            //: %1: why the model cannot be cross-validated; %2: what to add; %3: the model's
            //: name (bias, scale-bias, linear)
            return tr("%1 %2; until then the model selection cannot compare the %3 model with "
                      "the simpler ones and uses the best one it can cross-validate.");
        case DiagnosisCode::CvFitsNotValidated:
            //: %1: the model's name; %2: its unknowns; %3: the poses; %4: their distinct
            //: orientations; %5: the poses each leave-one-out fit keeps; %6: the orientations
            //: it needs; %7: the orientations the poses need
            return tr("The %1 model (%2 unknowns) fits these %3 poses in %4 distinct orientations "
                      "but cannot be cross-validated: each leave-one-out fit keeps %5 poses and "
                      "needs %6 distinct orientations, so the poses need %7.");
        case DiagnosisCode::CvCannotFit:
            //: %1: the model's name; %2: its unknowns; %3: the orientations a fit needs; %4:
            //: the orientations cross-validation needs; %5: the poses; %6: their distinct
            //: orientations
            return tr("The %1 model (%2 unknowns) needs %3 distinct orientations to be fitted and "
                      "%4 to be cross-validated; these %5 poses have %6.");
        case DiagnosisCode::CvAddPlanar:
            //: %1: the sensor axis (X, Y or Z), twice; %2: the poses to add
            return tr("All poses lie near one plane (rotations about sensor axis %1): add %2 more "
                      "poses with the sensor's %1 axis pointing up or down, or tilted 30° or more "
                      "out of that plane");
        case DiagnosisCode::CvAddOnePose:
            //: %1: the poses to add (1)
            return tr("Add %1 more pose with a new orientation (other faces up: +X, −X, +Y, −Y, "
                      "+Z, −Z, or tilts of about 45° between them), each held still for a few "
                      "seconds");
        case DiagnosisCode::CvAddPoses:
            //: %1: the poses to add
            return tr("Add %1 more poses with new orientations (other faces up: +X, −X, +Y, −Y, "
                      "+Z, −Z, or tilts of about 45° between them), each held still for a few "
                      "seconds");
        case DiagnosisCode::FitNoteModelNotDetermined:
            //: how the fit chose its model. %1: the model's name (linear, quadratic, …); %2: the
            //: parameter combinations left undetermined; %3: the tolerance, m/s²
            return tr("%1 model not determined: %2 parameter combination(s) with 1σ above %3 "
                      "m/s²");
        case DiagnosisCode::FitNoteSpherePinned:
            //: how the fit chose its model; no numbers
            return tr("the '1 g sphere' combination of S and b is pinned by convention: the "
                      "isotropic part of S is zero (trace of S = 0 in normalised units); outputs "
                      "away from 1 g carry that convention");
        case DiagnosisCode::FitNoteStoppedAtLinear:
            //: how the fit chose its model; no numbers
            return tr("stopped at the linear model: the quadratic terms are not determined");
        case DiagnosisCode::FitNoteMountsStated:
            //: %1: the mounts; %2: the trials used
            return tr("%1 mounts for %2 trials, as the session states: the trials of a mount "
                      "share its placement error");
        case DiagnosisCode::FitNoteMountsInferred:
            //: %1: the mounts; %2: the trials used
            return tr("%1 mounts for %2 trials, inferred from the recording (the session states "
                      "none): consecutive trials in the same placement with no handling between "
                      "them share one placement error; state `mount` per trial in the session to "
                      "override");
        case DiagnosisCode::FitNoteAllanNoise:
            //: where the fit's noise comes from; no numbers
            return tr("noise from the Allan noise model (white-noise density and bias "
                      "instability), not from each rest's own sample variance");
        case DiagnosisCode::FitNoteResidualsScaled:
            //: %1: √(χ²/dof), how many times larger; %2: χ²/dof
            return tr("residuals are %1× larger than the noise model predicts (χ²/dof = %2): "
                      "uncertainties scaled by √(χ²/dof)");
        case DiagnosisCode::FitNoteLinearModelError:
            //: %1: the linear model's model error, m/s²
            return tr("the linear model leaves about %1 m/s² of model error: combinations "
                      "resolved better than that are fitted");
        case DiagnosisCode::FitNoteStaticModelError:
            //: %1: the static model error σ_m, m/s²
            return tr("the static poses disagree with the model by %1 m/s² (1σ) beyond their "
                      "noise: weighted accordingly");
        case DiagnosisCode::FitNoteNotConverged:
            //: %1: the iterations made
            return tr("the fit did NOT converge in %1 iterations");
        case DiagnosisCode::FitNoteFixtureBeyondChecked:
            //: %1: the fixture precision stated, degrees; %2: the precision up to which U was
            //: checked, degrees
            return tr("the fixture places the sensor to %1° (1σ), beyond the %2° up to which the "
                      "stated uncertainty was checked on simulated sessions: a fixture with hard "
                      "stops (a face pressed against a bracket places to about 0.3°) makes the "
                      "calibration more precise");
        case DiagnosisCode::FitNoteFixtureBeyondCheckedEstimated:
            //: %1: the fixture precision estimated from the rests, degrees; %2: the precision
            //: up to which U was checked, degrees
            return tr("the fixture places the sensor to %1° (1σ, estimated from the rests), "
                      "beyond the %2° up to which the stated uncertainty was checked on simulated "
                      "sessions: a fixture with hard stops (a face pressed against a bracket "
                      "places to about 0.3°) makes the calibration more precise");
        case DiagnosisCode::JointNoteImpliedPrecision:
            //: joint mode. %1: the fixture precision the residuals imply, degrees; %2: the
            //: stated prior, degrees
            return tr("the static rows' residuals across gravity imply a fixture precision of "
                      "about %1°, the stated prior is %2°: check the setting");
        case DiagnosisCode::JointNoteSummary:
            //: joint mode. %1: the norm rows; %2: the trials' rests; %3: the extra poses; %4:
            //: the orientation rows; %5: the fixture prior, degrees; %6: the slide rows; %7:
            //: the gravity-norm residual RMS, m/s²; %8: the Gauss–Newton iterations
            return tr("joint mode: %1 norm rows (%2 rests + %3 poses), %4 orientation rows with a "
                      "stated fixture prior of %5°, %6 slide rows; gravity-norm residual rms %7 "
                      "m/s²; Gauss–Newton converged after %8 iteration(s)");
        case DiagnosisCode::JointNoteSummaryNotConverged:
            //: joint mode. %1: the norm rows; %2: the trials' rests; %3: the extra poses; %4:
            //: the orientation rows; %5: the fixture prior, degrees; %6: the slide rows; %7:
            //: the gravity-norm residual RMS, m/s²; %8: the Gauss–Newton iterations
            return tr("joint mode: %1 norm rows (%2 rests + %3 poses), %4 orientation rows with a "
                      "stated fixture prior of %5°, %6 slide rows; gravity-norm residual rms %7 "
                      "m/s²; Gauss–Newton did NOT converge after %8 iteration(s)");
        case DiagnosisCode::JointNoteNotConverged:
            //: joint mode; no numbers
            return tr("Gauss–Newton did NOT converge: the last iterate is not a calibration");
        case DiagnosisCode::JointSensitivityWeak:
            //: joint mode. %1: the largest change of the output on the 1 g sphere, m/s²; %2:
            //: the largest change of a parameter, in its σ; %3: that parameter's name; %4: what
            //: the fit without orientation rows gives (starts with "; "), or nothing
            return tr("the result depends weakly on the fixture prior: scaling it by 0.25 to 4 "
                      "moves the calibrated output by at most %1 m/s² on the 1 g sphere and no "
                      "parameter by more than %2 σ (%3)%4");
        case DiagnosisCode::JointSensitivityStrong:
            //: joint mode. %1: the largest change of the output on the 1 g sphere, m/s²; %2:
            //: the largest change of a parameter, in its σ; %3: that parameter's name; %4: what
            //: the fit without orientation rows gives (starts with "; "), or nothing
            return tr("the result depends strongly on the fixture prior: scaling it by 0.25 to 4 "
                      "moves the calibrated output by at most %1 m/s² on the 1 g sphere and no "
                      "parameter by more than %2 σ (%3)%4 — the prior is probably mis-stated: "
                      "measure the fixture's precision, or trust the fit only where the norm rows "
                      "and slides determine it");
        case DiagnosisCode::JointSensitivityNoOrientationRows:
            //: ends the sentence above. %1: the change of the output without orientation rows,
            //: m/s²; %2: the largest change of a parameter, in its σ
            return tr("; without orientation rows: %1 m/s², %2 σ");
        case DiagnosisCode::JointSensitivityNoOrientationRowsUndetermined:
            //: ends the sentence above; no numbers
            return tr("; without orientation rows the fit is not determined");
        case DiagnosisCode::UncertaintyFitNotDetermined:
            //: why no expanded uncertainty can be stated; no numbers
            return tr("the fit is not determined");
        case DiagnosisCode::UncertaintyFitNotDeterminedBecause:
            //: why no expanded uncertainty can be stated. %1: why the fit is not determined
            return tr("the fit is not determined: %1");
        case DiagnosisCode::UncertaintyNotFinite:
            //: why no expanded uncertainty can be stated; no numbers
            return tr("the fit's parameters or their covariance are not finite");
        case DiagnosisCode::UncertaintyUnseenCombination:
            //: why no expanded uncertainty can be stated. %1: the model's name (linear,
            //: quadratic, …)
            return tr("a combination of the %1 model's parameters is not seen by the data at all "
                      "(its information is zero): its uncertainty is unbounded");
        case DiagnosisCode::UncertaintyNotInvertible:
            //: why no expanded uncertainty can be stated. %1, %2, %3: the direction's x, y and z
            //: components, g
            return tr("the fitted model cannot be inverted at 1 g along (%1, %2, %3): its "
                      "calibrated output does not reach there");
        case DiagnosisCode::UncertaintyNotInvertibleInRange:
            //: why no expanded uncertainty can be stated. %1: the magnitude, g
            return tr("the fitted model cannot be inverted at %1 g, within the session's range");
        case DiagnosisCode::ThermalNoteOrderCv:
            //: %1: the drift polynomial's order; %2: its cross-validated RMS, mg
            return tr("order %1: cross-validated RMS %2 mg");
        case DiagnosisCode::ThermalNoteOrderCvChosen:
            //: %1: the drift polynomial's order (the one chosen); %2: its cross-validated RMS,
            //: mg
            return tr("order %1: cross-validated RMS %2 mg (chosen)");
        case DiagnosisCode::ThermalNoteShortStretches:
            //: %1: the still stretches left out
            return tr("%1 still stretch(es) shorter than two blocks were left out");
        case DiagnosisCode::ThermalNoteReferenceFromBase:
            //: %1: the reference temperature, °C
            return tr("reference temperature %1 °C: the mean of the base calibration's rests, "
                      "where it holds");
        case DiagnosisCode::ThermalNoteReferenceSoakMean:
            //: where the reference temperature comes from; no numbers
            return tr("the base calibration does not record its temperature: the reference is "
                      "the soak's mean temperature, so the compensation is right only if the "
                      "calibration was made there");
        }
        return {};
    }
    static QString where(const QString &where, const QString &what)
    {
        //: a file that cannot be read. %1: the file (with its line, or a JSON path); %2: why
        return tr("%1: %2").arg(where, what);
    }
    static QString listSeparator(DiagnosisCode code)
    {
        if (code == DiagnosisCode::AdviceRedoTrials || code == DiagnosisCode::NormResidualsLarge)
            //: between the items of a list in a diagnosis (the trials or poses to redo)
            return tr(", ");
        //: between the parts of a diagnosis (the reasons, the pieces of advice)
        return tr("; ");
    }
};

/// The words a DiagnosisArg::word may hold (diagnosisWords()), for lupdate.
const char *const kDiagnosisWords[] = {
    //: a model's name in a diagnosis (“the linear model is not determined …”)
    QT_TRANSLATE_NOOP("DiagnosisWord", "linear"),
    //: a model's name in a diagnosis (“the quadratic model is not determined …”)
    QT_TRANSLATE_NOOP("DiagnosisWord", "quadratic"),
    //: a model's name: quadratic, with the isotropic part of S set to zero by convention
    QT_TRANSLATE_NOOP("DiagnosisWord", "quadratic (1 g sphere pinned)"),
    //: a gravity-norm model's name: one common scale and three biases
    QT_TRANSLATE_NOOP("DiagnosisWord", "bias"),
    //: a gravity-norm model's name: a scale and a bias per axis
    QT_TRANSLATE_NOOP("DiagnosisWord", "scale-bias"),
    //: the raw output's units (“16384 counts per g”)
    QT_TRANSLATE_NOOP("DiagnosisWord", "counts"),
    //: the kind of file expected (“… is a folder, not a samples file”)
    QT_TRANSLATE_NOOP("DiagnosisWord", "samples file"),
    //: the kind of file expected (“… is a folder, not a JSON file”)
    QT_TRANSLATE_NOOP("DiagnosisWord", "JSON file"),
    //: the kind of file expected: a calibration kept in the history
    QT_TRANSLATE_NOOP("DiagnosisWord", "calibration file"),
    //: the kind of file expected: the calibration history's index
    QT_TRANSLATE_NOOP("DiagnosisWord", "calibration index"),
};

} // namespace

QString diagnosisWord(const std::string &word)
{
    for (const char *w : kDiagnosisWords)
        if (word == w)
            return QCoreApplication::translate("DiagnosisWord", w);
    return leftToRight(QString::fromStdString(word));
}

QString diagnosisTemplate(DiagnosisCode code)
{
    return DiagnosisText::sentence(code);
}

QString diagnosisArgText(const DiagnosisArg &a)
{
    switch (a.kind) {
    case DiagnosisArg::Kind::Name:
        return leftToRight(QString::fromStdString(a.text));
    case DiagnosisArg::Kind::Word:
        return diagnosisWord(a.text);
    case DiagnosisArg::Kind::Sentence:
        return a.sentence.empty() ? QString() : diagnosisText(a.sentence.front());
    case DiagnosisArg::Kind::Number:
        break;
    }
    const QLocale locale;
    QString s;
    if (!std::isfinite(a.value))
        s = QStringLiteral("–");
    else if (a.format == 'd')
        s = locale.toString(static_cast<qlonglong>(std::llround(a.value)));
    else
        s = locale.toString(a.value, a.format == 'f' ? 'f' : 'g', a.precision);
    if (a.sign && a.value > 0.0)
        s = locale.positiveSign() + s;
    return s;
}

QString diagnosisText(const Diagnosis &d)
{
    const QString text = DiagnosisText::sentence(d.code);
    // One pass over the sentence, so that nothing filled in is read as a placeholder.
    QString out;
    for (int i = 0; i < text.size(); ++i) {
        const QChar c = text[i];
        const QChar next = i + 1 < text.size() ? text[i + 1] : QChar();
        if (c == QLatin1Char('%') && next == QLatin1Char('L')) {
            QStringList items;
            for (const Diagnosis &item : d.items)
                items << diagnosisText(item);
            out += items.join(DiagnosisText::listSeparator(d.code));
            ++i;
        } else if (c == QLatin1Char('%') && next >= QLatin1Char('1') && next <= QLatin1Char('9')) {
            const auto k = static_cast<std::size_t>(next.unicode() - '1');
            out += k < d.args.size() ? diagnosisArgText(d.args[k]) : QStringLiteral("?");
            ++i;
        } else {
            out += c;
        }
    }
    return out;
}

QString inputErrorText(const InputError &e)
{
    if (e.diagnosis().empty())
        return leftToRight(QString::fromStdString(e.what()));
    const QString what = diagnosisText(e.diagnosis());
    if (e.where().empty())
        return what;
    return DiagnosisText::where(leftToRight(QString::fromStdString(e.where())), what);
}

QString diagnosisList(const std::vector<Diagnosis> &parts)
{
    QStringList words;
    for (const Diagnosis &d : parts)
        words << diagnosisText(d);
    return words.join(DiagnosisText::listSeparator(DiagnosisCode::AdviceCheckSession));
}

} // namespace accelcal::ui
