// Diagnoses as data (core/base/diagnosis.h): every code is in the table in order with its
// argument description; the English of each is the sentence `accelcal fit` printed before the
// codes existed (scripts grep it), numbers formatted as printf formatted them; lists join with
// the code's separator; a fit refused for disagreeing trials carries its reasons as codes.
#include "core/base/diagnosis.h"
#include "core/base/strformat.h"
#include "core/calib/estimator.h"
#include "core/calib/gravity_norm.h"
#include "core/calib/plan.h"
#include "core/io/input_file.h"
#include "core/io/samples_csv.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include <set>
#include <string>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_diagnosis {

using namespace accelcal;
using A = DiagnosisArg;

TEST(Diagnosis, EveryCodeIsInTheTableInOrderWithANameAndWhatItsNumbersAre)
{
    std::set<std::string> names;
    const auto &codes = diagnosisCodes();
    ASSERT_FALSE(codes.empty());
    for (std::size_t i = 0; i < codes.size(); ++i) {
        const DiagnosisInfo &c = codes[i];
        EXPECT_EQ(static_cast<std::size_t>(c.code), i) << c.name;
        EXPECT_EQ(&diagnosisInfo(c.code), &c);
        EXPECT_TRUE(names.insert(c.name).second) << c.name;
        // None alone says nothing.
        EXPECT_EQ(std::string(c.english) == "", c.code == DiagnosisCode::None) << c.name;
        EXPECT_NE(std::string(c.argsAre), "") << c.name;
        // A list is joined by something, and only a code with a list has a separator.
        EXPECT_EQ(std::string(c.english).find("%L") != std::string::npos, std::string(c.join) != "")
            << c.name;
        // Every placeholder %k is described for the translator.
        for (char k = '1'; k <= '9'; ++k) {
            if (std::string(c.english).find(std::string("%") + k) != std::string::npos) {
                EXPECT_NE(std::string(c.argsAre).find(std::string("%") + k), std::string::npos)
                    << c.name << " %" << k;
            }
        }
    }
}

TEST(Diagnosis, TheEnglishIsWhatTheCommandLinePrintedBefore)
{
    // The old strformat() calls, with the same numbers.
    const Diagnosis chi{
        DiagnosisCode::TrialsDisagree, {A::number(14.23456, 'g', 3), A::number(2.5, 'g', 3)}, {}};
    EXPECT_EQ(chi.english(),
              strformat("the trials disagree with each other: χ²/dof = %.3g (at most %.3g "
                        "expected) after weighting by noise, placement precision and model error",
                        14.23456, 2.5));
    const Diagnosis scale{DiagnosisCode::SensitivityOffNominal,
                          {A::name("y"), A::number(14876.123, 'g', 4),
                           A::number(-9.2, 'f', 0, true), A::number(16384.0, 'g', 6)},
                          {}};
    EXPECT_EQ(scale.english(),
              strformat("the %s sensitivity is %.4g units per g, %+.0f %% from the nominal %.6g: "
                        "no part is that far off its datasheet (a wrong range setting, wrong "
                        "caliper readings or wrong placements)",
                        "y", 14876.123, -9.2, 16384.0));
    EXPECT_EQ(Diagnosis({DiagnosisCode::SensitivityOffNominal,
                         {A::name("x"), A::number(1, 'g', 4), A::number(12.4, 'f', 0, true),
                          A::number(2, 'g', 6)},
                         {}})
                  .english()
                  .substr(0, 44),
              "the x sensitivity is 1 units per g, +12 % fr");
    const Diagnosis rejected{DiagnosisCode::TrialsRejected, {A::integer(7), A::integer(12)}, {}};
    EXPECT_EQ(rejected.english(), "7 of 12 trials were rejected: the rest were too few to trust");
    Diagnosis redo{DiagnosisCode::AdviceRedoTrials, {}, {}};
    for (const auto &[id, s] : {std::pair{"q08", 7.04}, std::pair{"w03", 4.96}})
        redo.items.push_back(
            {DiagnosisCode::RedoTrialItem, {A::name(id), A::number(s, 'f', 1)}, {}});
    const std::vector<Diagnosis> advice{
        {DiagnosisCode::AdviceCheckSession, {}, {}}, redo, {DiagnosisCode::AdviceForce, {}, {}}};
    EXPECT_EQ(englishJoined(advice, "; "),
              "check that the session's placements and caliper readings belong to this "
              "recording; the trials that disagree most are q08 (7.0σ), w03 (5.0σ): redo them; "
              "--force exports anyway, marked as not a valid calibration");
    const Diagnosis shortfall{
        DiagnosisCode::PrecisionShortfall,
        {A::number(2.0, 'g', 2), A::number(7.5612, 'g', 3), A::name("z"), A::number(5, 'g', 3)},
        {{DiagnosisCode::MoreMounts, {A::integer(31), A::integer(14)}, {}},
         {DiagnosisCode::FixtureCannotReach, {A::number(37.4, 'f', 0)}, {}}}};
    EXPECT_EQ(shortfall.english(),
              "precision target not reached: U(k=2) = 7.56 mg worst at 1 g (z axis), above the 5 "
              "mg required (--require-u). To reach it: about 31 mounts in all (now 14) of the "
              "kinds already made, as U falls with 1/√mounts; a better fixture alone cannot "
              "reach it (the fixture is 37 % of u_c²)");
}

TEST(Diagnosis, NoneIsEmptyAndPrintsNothing)
{
    const Diagnosis none;
    EXPECT_TRUE(none.empty());
    EXPECT_EQ(none.english(), "");
    std::ostringstream os;
    os << none << "|" << Diagnosis{DiagnosisCode::NotConverged, {A::integer(50)}, {}};
    EXPECT_EQ(os.str(), "|the fit did not converge in 50 iterations");
    EXPECT_FALSE(Diagnosis({DiagnosisCode::CombinationWhat, {}, {}}).empty());
}

TEST(Diagnosis, AWordIsOneOfTheVocabularyTheGuiTranslates)
{
    // The models' names are the words, as describe() gives them.
    std::set<std::string> models;
    for (ModelVariant v :
         {ModelVariant::Linear, ModelVariant::Quadratic, ModelVariant::QuadraticSpherePinned}) {
        EXPECT_EQ(A::word(describe(v)).english(), describe(v));
        models.insert(describe(v));
    }
    for (NormModel m :
         {NormModel::Bias, NormModel::ScaleBias, NormModel::Linear, NormModel::Quadratic})
        models.insert(A::word(toString(m)).english());
    models.insert("counts"); // the raw units' default (gravityNormInconsistencies)
    // The kinds of file the readers name (InputFile's `what`).
    for (const char *kind :
         {"samples file", "JSON file", "calibration file", "calibration index"}) {
        EXPECT_EQ(fileKind(kind).kind, A::Kind::Word) << kind;
        models.insert(kind);
    }
    EXPECT_EQ(fileKind("table file").kind, A::Kind::Name); // any other as it is
    EXPECT_EQ(models, std::set<std::string>(diagnosisWords().begin(), diagnosisWords().end()));
    EXPECT_THROW(A::word("cubic"), std::logic_error);
    EXPECT_EQ(A::word("linear").kind, A::Kind::Word);
}

TEST(Diagnosis, TheNotDeterminedRefusalIsWhatTheCommandLinePrintedBefore)
{
    // The old words of lsq.cpp, estimator.cpp and joint.cpp, with the same numbers.
    const auto said = [](DiagnosisCode c) { return Diagnosis{c, {}, {}}; };
    using C = DiagnosisCode;
    const Diagnosis sphere{C::SphereWhat, {A::name("x, y, z")}, {}};
    EXPECT_EQ(sphere.english(), "S·E2 + b: the '1 g sphere' combination of outputs x, y, z");
    EXPECT_EQ(said(C::SphereWhy).english(),
              "every static pose sits on the 1 g surface, where Ex²+Ey²+Ez² is nearly "
              "constant, so adding c·(Ex²+Ey²+Ez²) and subtracting c from b changes "
              "nothing there; rail slides (a few per cent of g, perpendicular to "
              "gravity) see it only faintly");
    EXPECT_EQ(said(C::SphereAdvice).english(),
              "add data at other magnitudes: faster slides (≈0.3 g) or the table's "
              "rotation experiments");
    EXPECT_EQ(said(C::CrossTermsWhat).english(), "A (cross-product terms)");
    EXPECT_EQ(said(C::CrossTermsWhy).english(),
              "no static pose has gravity shared between two fixture axes, so Ex·Ey, "
              "Ey·Ez and Ez·Ex never differ from zero enough to be told apart");
    EXPECT_EQ(said(C::CrossTermsAdvice).english(),
              "add tilted poses on the 45° wedge (gravity split between two axes)");
    EXPECT_EQ(said(C::ScaleBiasWhat).english(), "T and b (scale, misalignment and bias)");
    EXPECT_EQ(said(C::ScaleBiasWhy).english(),
              "gravity was seen along too few fixture directions to separate the "
              "scale of each axis from its bias");
    EXPECT_EQ(said(C::ScaleBiasAdvice).english(),
              "add placements with other faces up (each of ±x, ±y, ±z once)");
    EXPECT_EQ(said(C::QuadraticTermsWhat).english(), "S (quadratic terms)");
    EXPECT_EQ(said(C::QuadraticTermsWhy).english(),
              "the poses do not separate the squares Ex², Ey², Ez² from the linear terms");
    EXPECT_EQ(said(C::QuadraticTermsAdvice).english(),
              "add the opposite faces (−x, −y, −z up) and wedge poses");
    EXPECT_EQ(said(C::CombinationWhat).english(), "a combination of the parameters");
    EXPECT_EQ(said(C::CombinationWhy).english(), "the trials do not constrain it");
    EXPECT_EQ(said(C::CombinationAdvice).english(), "add more placements");
    EXPECT_EQ(said(C::FrameRotationWhat).english(),
              "the orientation of the output frame (3 rotations)");
    EXPECT_EQ(said(C::FrameRotationWhy).english(),
              "norm rows, displacement magnitudes and velocities are unchanged when "
              "the output frame is rotated");
    EXPECT_EQ(said(C::FrameRotationAdvice).english(),
              "state a fixture prior (orientation rows), or use accelcal static-fit, "
              "which fixes the frame by the upper-triangular convention");
    EXPECT_EQ(said(C::NormDeformationWhat).english(),
              "norm-preserving deformations of the quadratic terms");
    EXPECT_EQ(said(C::NormDeformationAdvice).english(),
              "use the linear model, or add orientation rows (a fixture prior) or slides");

    // The refusal cites the first undetermined combination and what to add for it.
    const Diagnosis refusal{
        C::ModelNotDetermined,
        {A::word("linear"), A::cite(said(C::ScaleBiasWhat)), A::cite(said(C::ScaleBiasAdvice))},
        {}};
    EXPECT_EQ(refusal.english(),
              "the " + describe(ModelVariant::Linear) +
                  " model is not determined by these trials: " + said(C::ScaleBiasWhat).english() +
                  " (" + said(C::ScaleBiasAdvice).english() + ")");
    const Diagnosis coarse{
        C::ModelNotDeterminedCoarseFixture, {A::cite(refusal), A::number(1.5, 'f', 2)}, {}};
    EXPECT_EQ(coarse.english(),
              refusal.english() +
                  strformat("; but with the fixture precision given, %.2f°, more placements "
                            "help only slowly (U falls with 1/√mounts): a fixture with hard "
                            "stops (about 0.3°) helps more",
                            1.5));
    EXPECT_EQ(Diagnosis({C::TooFewUsableTrials, {A::integer(1), A::integer(12)}, {}}).english(),
              strformat("only %zu usable trial(s) of %zu: nothing can be determined",
                        std::size_t{1}, std::size_t{12}));
    EXPECT_EQ(Diagnosis({C::JointModelNotDetermined,
                         {A::word("quadratic"), A::integer(3), A::number(0.0123456, 'g', 3)},
                         {}})
                  .english(),
              strformat("the %s model is not determined: %zu combination(s) with 1σ above "
                        "%.3g m/s²",
                        "quadratic", std::size_t{3}, 0.0123456));
}

TEST(Diagnosis, TheThermalRefusalsAreWhatTheCommandLinePrintedBefore)
{
    // The old words of core/calib/thermal.cpp, with the same numbers.
    using C = DiagnosisCode;
    EXPECT_EQ(Diagnosis({C::ThermalNoTemperature, {}, {}}).english(),
              "the soak recording has no temperature (no temp_c column): record it "
              "from a sensor that reports its temperature");
    EXPECT_EQ(Diagnosis({C::ThermalBadOrder, {A::integer(4)}, {}}).english(),
              strformat("the order must be 1, 2 or 3 (or 0 to choose it), not %d", 4));
    EXPECT_EQ(Diagnosis({C::ThermalNoStillStretches, {A::name("only 1 samples")}, {}}).english(),
              std::string("the soak recording cannot be read as still stretches: ") +
                  "only 1 samples");
    EXPECT_EQ(
        Diagnosis({C::ThermalTooFewBlocks, {A::integer(7), A::number(10.0, 'f', 0)}, {}}).english(),
        strformat("the soak holds only %zu still blocks of %.0f s: record the "
                  "sensor lying still for the whole warm-up (at least 10 minutes)",
                  std::size_t{7}, 10.0));
    const std::string coldHot =
        "let the sensor warm up from cold while it lies still (e.g. after 30 minutes in a "
        "refrigerator, or in a warm box), and record the whole warm-up";
    EXPECT_EQ(Diagnosis({C::ThermalSwingTooSmall,
                         {A::number(2.04, 'f', 1), A::number(24.0, 'f', 1),
                          A::number(26.04, 'f', 1), A::integer(2), A::number(10.0, 'f', 0)},
                         {}})
                  .english(),
              strformat("the soak's temperature covers only %.1f °C (%.1f–%.1f °C); a drift of "
                        "order %d needs at least %.0f °C, or its coefficients are set by noise "
                        "and extrapolate wildly: %s",
                        2.04, 24.0, 26.04, 2, 10.0, coldHot.c_str()));
    EXPECT_EQ(Diagnosis({C::ThermalOutsideOperatingRange,
                         {A::number(-50.0, 'f', 1), A::number(20.0, 'f', 1),
                          A::number(-40.0, 'f', 0), A::number(125.0, 'f', 0)},
                         {}})
                  .english(),
              strformat("the soak's temperature (%.1f–%.1f °C) is outside %.0f…%.0f °C, the "
                        "widest operating range of the supported parts' datasheets: a drift "
                        "measured there does not describe the part in use; soak it within its "
                        "operating range",
                        -50.0, 20.0, -40.0, 125.0));
    EXPECT_EQ(Diagnosis({C::ThermalReferenceOutsideSoak,
                         {A::number(25.0, 'f', 1), A::number(40.0, 'f', 1), A::number(60.0, 'f', 1),
                          A::number(5.0, 'f', 0)},
                         {}})
                  .english(),
              strformat("the reference temperature %.1f °C is outside the soak's %.1f–%.1f °C "
                        "(by more than %.0f °C): the drift would be pinned to zero where it was "
                        "not measured and extrapolated to the soak; record a soak that spans "
                        "the temperature the base calibration was made at, or give --reference "
                        "within the soak",
                        25.0, 40.0, 60.0, 5.0));
    for (int poses : {1, 3}) {
        const Diagnosis d =
            poses == 1 ? Diagnosis{C::ThermalSensitivityOnePose,
                                   {A::name("y"), A::number(0.0, 'f', 2)},
                                   {}}
                       : Diagnosis{C::ThermalSensitivityPoses,
                                   {A::name("y"), A::number(0.0, 'f', 2), A::integer(poses)},
                                   {}};
        EXPECT_EQ(d.english(),
                  strformat("sensitivity drift on axis %c needs poses in which that axis feels "
                            "different gravity (its levels span %.2f g over %d pose%s): soak "
                            "the sensor in at least two poses, e.g. with %c up and %c down, or "
                            "fit the offset drift only",
                            'y', 0.0, poses, poses == 1 ? "" : "s", 'y', 'y'));
    }
    EXPECT_EQ(Diagnosis({C::ThermalNotCrossValidated, {}, {}}).english(),
              "the cross-validation could not predict any held-out temperature range "
              "(each pose lies in one narrow range): soak in fewer, longer poses");
    EXPECT_EQ(Diagnosis({C::ThermalRankDeficient, {}, {}}).english(),
              "the soak does not determine the drift polynomial (rank-deficient)");
}

TEST(Diagnosis, TheStaticFitsWordsAreWhatTheCommandLinePrintedBefore)
{
    // The old ostringstream and snprintf words of static_intervals.cpp, gravity_norm.cpp and
    // gravity_norm_selection.cpp, with the same numbers.
    using C = DiagnosisCode;
    const Diagnosis counted{
        C::PosesCounted,
        {A::integer(7), A::integer(6), A::number(10.0, 'g', 6), A::integer(9), A::integer(10)},
        {}};
    EXPECT_EQ(counted.english(), "7 static poses, 6 distinct orientations (within 10 deg counts "
                                 "as one); the fit with 9 unknowns needs at least 10.");
    EXPECT_EQ(Diagnosis({C::PosesTooFew, {A::cite(counted), A::integer(4)}, {}}).english(),
              counted.english() +
                  " Add 4 more poses in new orientations (other faces up: +X, -X, +Y, -Y, +Z, "
                  "-Z, and tilts of about 45 deg between them), each held still for a few "
                  "seconds.");
    EXPECT_EQ(
        Diagnosis({C::PosesPlanar, {A::cite(counted), A::name("Z"), A::integer(2)}, {}}).english(),
        counted.english() +
            " All poses lie near one plane (rotations about sensor axis Z, or a cone about "
            "it): the scale, bias and misalignment of that axis are not determined. Add at "
            "least 2 poses with the sensor's Z axis pointing up or down, or tilted 30 deg "
            "or more out of that plane.");
    EXPECT_EQ(Diagnosis({C::NormRankDeficient, {A::number(3.2e-9, 'f', 6), A::cite(counted)}, {}})
                  .english(),
              "the Jacobian at the solution is rank deficient (relative singular value " +
                  std::to_string(3.2e-9) + "): " + counted.english());
    EXPECT_EQ(Diagnosis({C::NormNotConverged, {A::integer(200)}, {}}).english(),
              "Levenberg-Marquardt did not converge in " + std::to_string(200) + " iterations");
    EXPECT_EQ(Diagnosis({C::NormPoseSigmaCount, {A::integer(3), A::integer(4)}, {}}).english(),
              "gravity-norm fit: 3 pose σ for 4 poses");
    // The quadratic model's refusal, as kQuadraticNormRefusal said it.
    EXPECT_EQ(
        Diagnosis({C::NormQuadraticNotDetermined, {}, {}}).english(),
        "the quadratic model is not determined by gravity norms alone: every static pose lies on "
        "the 1 g surface, an ellipsoid Q(E) = 1 in raw output space, and Q(E) - 1 is itself a "
        "combination of the squared, cross-product, linear and constant regressors. Adding "
        "c*(Q(E) - 1) to any output axis leaves the output at every pose, and so every norm, "
        "unchanged while changing it arbitrarily away from 1 g (and rotations of the quadratic "
        "terms are invisible too), so such a fit is set by noise. Use the linear model, or add "
        "known-orientation rows and slide displacements (accelcal fit) or data at other "
        "magnitudes");
    char buf[400];
    for (const bool given : {true, false}) {
        std::snprintf(buf, sizeof buf,
                      "the sensitivity of %s (T_%s%s x nominal / g = %.3g) is %.0f %% from the "
                      "%s %.6g %s per g (limit %.0f %%)",
                      "y", "y", "y", 4.0123, 301.23, given ? "nominal" : "poses' own scale, about",
                      16384.0, "counts", 20.0);
        EXPECT_EQ(
            Diagnosis({given ? C::NormSensitivityOffNominal : C::NormSensitivityOffOwnScale,
                       {A::name("y"), A::number(4.0123, 'g', 3), A::number(301.23, 'f', 0),
                        A::number(16384.0, 'g', 6), A::word("counts"), A::number(20.0, 'f', 0)},
                       {}})
                .english(),
            buf);
    }
    std::snprintf(buf, sizeof buf,
                  "pose %zu disagrees with the others: fitted without it, the others "
                  "agree to %.2g m/s^2 (1 sigma) but predict its norm %+.3g m/s^2 off "
                  "(%.0f times that, limit %.0f times and %.1f %% of g); redo that pose, held "
                  "still, and check that the sensor was not touched during it",
                  std::size_t{5}, 0.01234, -1.9876, 161.07, 10.0, 0.5);
    EXPECT_EQ(
        Diagnosis({C::NormPoseOutlier,
                   {A::integer(5), A::number(0.01234, 'g', 2), A::number(-1.9876, 'g', 3, true),
                    A::number(161.07, 'f', 0), A::number(10.0, 'f', 0), A::number(0.5, 'f', 1)},
                   {}})
            .english(),
        buf);
    Diagnosis large{C::NormResidualsLarge,
                    {A::number(0.5123, 'g', 3), A::number(5.22, 'f', 1), A::number(3.0, 'f', 0)},
                    {}};
    for (const auto &[pose, r] : {std::pair{11, -1.234}, std::pair{3, 0.0567}})
        large.items.push_back(
            {C::NormPoseResidualItem, {A::integer(pose), A::number(r, 'g', 3, true)}, {}});
    std::snprintf(buf, sizeof buf,
                  "the gravity-norm residual RMS %.3g m/s^2 is %.1f %% of g (limit %.0f %%): "
                  "the poses do not agree on one calibration; largest residuals: %s; redo "
                  "those poses, held still, and check the recording",
                  0.5123, 5.22, 3.0, "pose 11 (-1.23 m/s^2), pose 3 (+0.0567 m/s^2)");
    EXPECT_EQ(large.english(), buf);

    // Cross-validation: why, what to add and the model, as one paragraph.
    const Diagnosis fits{C::CvFitsNotValidated,
                         {A::word("linear"), A::integer(9), A::integer(10), A::integer(10),
                          A::integer(9), A::integer(10), A::integer(11)},
                         {}};
    const Diagnosis one{C::CvAddOnePose, {A::integer(1)}, {}};
    EXPECT_EQ(
        Diagnosis({C::CvAdvice, {A::cite(fits), A::cite(one), A::word("linear")}, {}}).english(),
        "The linear model (9 unknowns) fits these 10 poses in 10 distinct orientations but "
        "cannot be cross-validated: each leave-one-out fit keeps 9 poses and needs 10 "
        "distinct orientations, so the poses need 11. Add 1 more pose with a new "
        "orientation (other faces up: +X, -X, +Y, -Y, +Z, -Z, or tilts of about 45 deg "
        "between them), each held still for a few seconds; until then the model selection "
        "cannot compare the linear model with the simpler ones and uses the best one it "
        "can cross-validate.");
    const Diagnosis cannot{C::CvCannotFit,
                           {A::word("scale-bias"), A::integer(6), A::integer(7), A::integer(8),
                            A::integer(5), A::integer(5)},
                           {}};
    const Diagnosis planar{C::CvAddPlanar, {A::name("X"), A::integer(3)}, {}};
    EXPECT_EQ(
        Diagnosis({C::CvAdvice, {A::cite(cannot), A::cite(planar), A::word("scale-bias")}, {}})
            .english(),
        "The scale-bias model (6 unknowns) needs 7 distinct orientations to be fitted and 8 "
        "to be cross-validated; these 5 poses have 5. All poses lie near one plane "
        "(rotations about sensor axis X): add 3 more poses with the sensor's X axis "
        "pointing up or down, or tilted 30 deg or more out of that plane; until then the "
        "model selection cannot compare the scale-bias model with the simpler ones and "
        "uses the best one it can cross-validate.");
    EXPECT_EQ(Diagnosis({C::CvAddPoses, {A::integer(4)}, {}}).english(),
              "Add 4 more poses with new orientations (other faces up: +X, -X, +Y, -Y, +Z, -Z, "
              "or tilts of about 45 deg between them), each held still for a few seconds");
}

TEST(Diagnosis, TheAcquisitionWordsAreWhatTheCommandLinePrintedBefore)
{
    using C = DiagnosisCode;
    const auto f2 = [](double v) { return A::number(v, 'f', 2); };
    // Segmentation's reasons, as segment.cpp's strformat() printed them.
    EXPECT_EQ(Diagnosis({C::SegmentTooFewSamples, {A::integer(12)}, {}}).english(),
              "the window holds only 12 samples");
    EXPECT_EQ(Diagnosis({C::SegmentNotStill, {f2(1.234), f2(2.5)}, {}}).english(),
              strformat("not still: motion at t = %.2f–%.2f s (a static trial must be still "
                        "throughout)",
                        1.234, 2.5));
    EXPECT_EQ(Diagnosis({C::SegmentNoMotion,
                         {f2(0.0), f2(4.9), A::number(2.345, 'f', 1), A::number(16.4, 'f', 0),
                          A::number(30.0, 'f', 0), A::number(8.0, 'f', 0)},
                         {}})
                  .english(),
              strformat("no motion found between t = %.2f and %.2f s: the mean never leaves the "
                        "rest mean by more than %.1fσ (χ² %.0f of %.0f needed) and the variance "
                        "never rises above %.0f× the rest noise",
                        0.0, 4.9, 2.345, 16.4, 30.0, 8.0));
    EXPECT_EQ(Diagnosis({C::SegmentTwoBursts, {f2(1.0), f2(1.5), f2(2.25), f2(3.0)}, {}}).english(),
              strformat("two separate motion bursts, at t = %.2f–%.2f s and %.2f–%.2f s: one "
                        "slide per trial",
                        1.0, 1.5, 2.25, 3.0));
    EXPECT_EQ(Diagnosis({C::SegmentMotionAtStart, {f2(2.3)}, {}}).english(),
              "the motion touches the start of the window (t = 2.30 s): the trial must begin at "
              "rest");
    EXPECT_EQ(Diagnosis({C::SegmentMotionAtEnd, {f2(7.0)}, {}}).english(),
              "the motion touches the end of the window (t = 7.00 s): the trial must end at rest");
    EXPECT_EQ(Diagnosis({C::SegmentNoRestBefore, {f2(0.2), f2(1.2), f2(0.45)}, {}}).english(),
              strformat("no rest before the slide: only %.2f s of stillness before t = %.2f s "
                        "(at least %.2f s needed)",
                        0.2, 1.2, 0.45));
    EXPECT_EQ(Diagnosis({C::SegmentNoRestAfter, {f2(0.2), f2(3.2), f2(0.45)}, {}}).english(),
              strformat("no rest after the slide: only %.2f s of stillness after t = %.2f s (at "
                        "least %.2f s needed)",
                        0.2, 3.2, 0.45));
    // The plans' instructions, as plan.cpp built them.
    std::vector<PlannedTrial> plan = recommendedPlan();
    EXPECT_EQ(plan.front().instruction.english(), "fixture face +x up, axis +y along the rail");
    EXPECT_EQ(plan[24].instruction.english(),
              "45° wedge, fixture face +z on the wedge, axis +x along the rail, leaning left");
    EXPECT_EQ(plan[36].instruction.english(),
              "45° wedge, fixture face +z on the wedge, axis +x along the rail, leaning right");
    EXPECT_EQ(plan[48].instruction.english(),
              "45° wedge leaning forward, fixture face +z on the wedge, axis +x along the rail: "
              "hold still");
    EXPECT_EQ(plan[60].instruction.english(),
              "45° wedge leaning backward, fixture face +z on the wedge, axis +x along the rail: "
              "hold still");
    EXPECT_EQ(plan.back().instruction.english(),
              "45° wedge leaning sideways, fixture face -y on the wedge, axis +x along the rail: "
              "hold still");
    EXPECT_EQ(facesPlan().front().instruction.english(), "fixture face +z up: hold still");
    EXPECT_EQ(oneRailPlan().front().instruction.english(),
              "fixture face +z up, axis +x along the rail");
    EXPECT_EQ(dynamicPlan().front().instruction.english(),
              "fixture face +x up, axis +y along the rail, a brisk push");
    const std::vector<PlannedTrial> candidates = candidatePlacements();
    EXPECT_EQ(candidates[24].instruction.english(),
              "45° wedge, fixture face +x on the wedge, axis +y along the rail, wedge leaning "
              "forward");
    EXPECT_EQ(candidates[25].instruction.english(),
              "45° wedge, fixture face +x on the wedge, axis +y along the rail, wedge leaning "
              "sideways");
    EXPECT_EQ(Diagnosis({C::PlanAsRecorded, {}, {}}).english(), "as recorded");
    // The readers' and the static detection's notes.
    const CsvReadResult torn = parseSamplesCsv("t,ex,ey,ez\n0,1,2,3\n0.01,1,2,3\n0.02,1", "s.csv");
    ASSERT_EQ(torn.notes.size(), 1u);
    EXPECT_EQ(torn.notes[0].english(),
              "s.csv:4: the last line has no line end (a torn write?) and was ignored");
    EXPECT_EQ(Diagnosis({C::SamplesDeviceCommentUnread, {A::name("s.csv:1"), A::name("why")}, {}})
                  .english(),
              "s.csv:1: the device comment could not be read (why) and was ignored");
    EXPECT_EQ(Diagnosis({C::SessionWindowClippedLast,
                         {A::name("'s1'"), A::number(10.0004, 'f', 6), A::number(10.0, 'f', 6)},
                         {}})
                  .english(),
              strformat("trial %s: window end %.6f s clipped to the recording's %s sample at "
                        "%.6f s",
                        "'s1'", 10.0004, "last", 10.0));
    EXPECT_EQ(Diagnosis({C::SessionWindowClippedFirst,
                         {A::name("'s1'"), A::number(-0.0004, 'f', 6), A::number(0.0, 'f', 6)},
                         {}})
                  .english(),
              strformat("trial %s: window end %.6f s clipped to the recording's %s sample at "
                        "%.6f s",
                        "'s1'", -0.0004, "first", 0.0));
    EXPECT_EQ(Diagnosis({C::StaticRestNotWhite, {A::number(3.5, 'f', 6)}, {}}).english(),
              "the initial rest varies far more than white noise would (q99/median = " +
                  std::to_string(3.5) +
                  "): was the sensor really still? Check the initial-rest duration");
    EXPECT_EQ(Diagnosis({C::StaticMotionInRest, {A::number(1.25, 'f', 6)}, {}}).english(),
              "motion inside the initial rest: its longest still part (" + std::to_string(1.25) +
                  " s) is used");
    // The readers' errors.
    EXPECT_EQ(Diagnosis({C::FileIsFolder, {A::word("samples file")}, {}}).english(),
              "is a folder, not a samples file");
    EXPECT_EQ(
        Diagnosis(
            {C::FileCannotOpen, {A::word("JSON file"), A::name("No such file or directory")}, {}})
            .english(),
        "cannot open the JSON file for reading (No such file or directory)");
    EXPECT_EQ(Diagnosis({C::SamplesTimeRepeats,
                         {A::number(0.5, 'g', 9), A::number(0.5, 'g', 9), A::integer(3)},
                         {}})
                  .english(),
              "t = 0.5 repeats the previous sample's t = 0.5 (line 3): t must be strictly "
              "increasing");
    EXPECT_EQ(Diagnosis({C::FileTooLarge, {A::integer(64), A::word("JSON file")}, {}}).english(),
              "is larger than 64 MB: this is not a JSON file");
}

TEST(Diagnosis, AReadersErrorCarriesItsDiagnosisAndTheSameWhat)
{
    try {
        parseSamplesCsv("t,ex,ey,ez\n0,1,2,3\n0,1,2,3\n", "s.csv");
        FAIL() << "accepted";
    } catch (const InputError &e) {
        EXPECT_EQ(e.diagnosis().code, DiagnosisCode::SamplesTimeRepeats);
        EXPECT_EQ(e.where(), "s.csv:3");
        EXPECT_STREQ(e.what(), "s.csv:3: t = 0 repeats the previous sample's t = 0 (line 2): t "
                               "must be strictly increasing");
    }
    try {
        readSamplesCsv(".");
        FAIL() << "accepted";
    } catch (const InputError &e) {
        EXPECT_EQ(e.diagnosis().code, DiagnosisCode::FileIsFolder);
        EXPECT_STREQ(e.what(), ".: is a folder, not a samples file");
    }
}

TEST(Diagnosis, TheFitsNotesSayWhatTheyAlwaysSaid)
{
    // The strformat() calls of lsq.cpp, estimator.cpp, consistency.cpp and mounts.cpp, with the
    // same numbers, before the notes became diagnoses.
    using C = DiagnosisCode;
    EXPECT_EQ(Diagnosis({C::FitNoteModelNotDetermined,
                         {A::word("quadratic"), A::integer(3), A::number(0.0123456, 'g', 3)},
                         {}})
                  .english(),
              strformat("%s model not determined: %zu parameter combination(s) with 1σ above "
                        "%.3g m/s²",
                        "quadratic", std::size_t{3}, 0.0123456));
    EXPECT_EQ(Diagnosis({C::FitNoteSpherePinned, {}, {}}).english(),
              "the '1 g sphere' combination of S and b is pinned by convention: the isotropic "
              "part of S is zero (trace of S = 0 in normalised units); outputs away from 1 g "
              "carry that convention");
    EXPECT_EQ(Diagnosis({C::FitNoteStoppedAtLinear, {}, {}}).english(),
              "stopped at the linear model: the quadratic terms are not determined");
    EXPECT_EQ(Diagnosis({C::FitNoteMountsStated, {A::integer(12), A::integer(24)}, {}}).english(),
              strformat("%d mounts for %zu trials, as the session states: the trials of a mount "
                        "share its placement error",
                        12, std::size_t{24}));
    EXPECT_EQ(
        Diagnosis({C::FitNoteMountsInferred, {A::integer(26), A::integer(52)}, {}}).english(),
        strformat("%d mounts for %zu trials, inferred from the recording (the session states "
                  "none): consecutive trials in the same placement with no handling between them "
                  "share one placement error; state `mount` per trial in the session to override",
                  26, std::size_t{52}));
    EXPECT_EQ(Diagnosis({C::FitNoteAllanNoise, {}, {}}).english(),
              "noise from the Allan noise model (white-noise density and bias instability), not "
              "from each rest's own sample variance");
    const double ratio = 7.123;
    EXPECT_EQ(Diagnosis({C::FitNoteResidualsScaled,
                         {A::number(std::sqrt(ratio), 'f', 2), A::number(ratio, 'f', 2)},
                         {}})
                  .english(),
              strformat("residuals are %.2f× larger than the noise model predicts (χ²/dof = "
                        "%.2f): uncertainties scaled by √(χ²/dof)",
                        std::sqrt(ratio), ratio));
    EXPECT_EQ(Diagnosis({C::FitNoteLinearModelError, {A::number(0.004567, 'g', 3)}, {}}).english(),
              strformat("the linear model leaves about %.3g m/s² of model error: combinations "
                        "resolved better than that are fitted",
                        0.004567));
    EXPECT_EQ(Diagnosis({C::FitNoteStaticModelError, {A::number(0.01987, 'g', 3)}, {}}).english(),
              strformat("the static poses disagree with the model by %.3g m/s² (1σ) beyond their "
                        "noise: weighted accordingly",
                        0.01987));
    EXPECT_EQ(Diagnosis({C::FitNoteNotConverged, {A::integer(50)}, {}}).english(),
              strformat("the fit did NOT converge in %d iterations", 50));
    for (const bool estimated : {false, true})
        EXPECT_EQ(Diagnosis({estimated ? C::FitNoteFixtureBeyondCheckedEstimated
                                       : C::FitNoteFixtureBeyondChecked,
                             {A::number(1.234, 'f', 2), A::number(1.0, 'f', 2)},
                             {}})
                      .english(),
                  strformat("the fixture places the sensor to %.2f° (1σ%s), beyond the %.2f° up "
                            "to which the stated uncertainty was checked on simulated sessions: "
                            "a fixture with hard stops (a face pressed against a bracket places "
                            "to about 0.3°) makes the calibration more precise",
                            1.234, estimated ? ", estimated from the rests" : "", 1.0));
}

TEST(Diagnosis, TheJointModesNotesAndSensitivitySayWhatTheyAlwaysSaid)
{
    using C = DiagnosisCode;
    EXPECT_EQ(Diagnosis({C::JointNoteImpliedPrecision,
                         {A::number(0.4876, 'g', 2), A::number(0.05, 'g', 2)},
                         {}})
                  .english(),
              strformat("the static rows' residuals across gravity imply a fixture precision of "
                        "about %.2g°, the stated prior is %.2g°: check the setting",
                        0.4876, 0.05));
    for (const bool converged : {true, false})
        EXPECT_EQ(Diagnosis({converged ? C::JointNoteSummary : C::JointNoteSummaryNotConverged,
                             {A::integer(30), A::integer(24), A::integer(6), A::integer(48),
                              A::number(0.2, 'g', 3), A::integer(40), A::number(0.003456, 'g', 3),
                              A::integer(7)},
                             {}})
                      .english(),
                  strformat("joint mode: %d norm rows (%zu rests + %zu poses), %d orientation rows "
                            "with a stated fixture prior of %.3g°, %d slide rows; gravity-norm "
                            "residual rms %.3g m/s²; Gauss–Newton %s after %d iteration(s)",
                            30, std::size_t{24}, std::size_t{6}, 48, 0.2, 40, 0.003456,
                            converged ? "converged" : "did NOT converge", 7));
    EXPECT_EQ(Diagnosis({C::JointNoteNotConverged, {}, {}}).english(),
              "Gauss–Newton did NOT converge: the last iterate is not a calibration");
    // The sensitivity study's sentence: weak or strong, with what the refit without orientation
    // rows gave, or that it was not determined, or nothing.
    const auto old = [](bool strong, int without) {
        std::string text = strformat("the result depends %s on the fixture prior: scaling it by "
                                     "0.25 to 4 moves the calibrated output by at most %.2g m/s² "
                                     "on the 1 g sphere and no parameter by more than %.2g σ (%s)",
                                     strong ? "strongly" : "weakly", 0.03912, 23.45, "A[y,zx]");
        if (without == 1)
            text += strformat("; without orientation rows: %.2g m/s², %.2g σ", 0.0123, 1.567);
        if (without == 2)
            text += "; without orientation rows the fit is not determined";
        if (strong)
            text += " — the prior is probably mis-stated: measure the fixture's precision, or "
                    "trust the fit only where the norm rows and slides determine it";
        return text;
    };
    for (const bool strong : {false, true})
        for (const int without : {0, 1, 2}) {
            const Diagnosis w =
                without == 1   ? Diagnosis{C::JointSensitivityNoOrientationRows,
                                         {A::number(0.0123, 'g', 2), A::number(1.567, 'g', 2)},
                                         {}}
                : without == 2 ? Diagnosis{C::JointSensitivityNoOrientationRowsUndetermined, {}, {}}
                               : Diagnosis{};
            EXPECT_EQ(Diagnosis({strong ? C::JointSensitivityStrong : C::JointSensitivityWeak,
                                 {A::number(0.03912, 'g', 2), A::number(23.45, 'g', 2),
                                  A::name("A[y,zx]"), A::cite(w)},
                                 {}})
                          .english(),
                      old(strong, without))
                << strong << " " << without;
        }
}

TEST(Diagnosis, TheUncertaintysRefusalAndTheThermalNotesSayWhatTheyAlwaysSaid)
{
    using C = DiagnosisCode;
    EXPECT_EQ(Diagnosis({C::UncertaintyFitNotDetermined, {}, {}}).english(),
              "the fit is not determined");
    const Diagnosis refusal{C::TooFewUsableTrials, {A::integer(1), A::integer(6)}, {}};
    EXPECT_EQ(Diagnosis({C::UncertaintyFitNotDeterminedBecause, {A::cite(refusal)}, {}}).english(),
              "the fit is not determined: " + refusal.english());
    EXPECT_EQ(Diagnosis({C::UncertaintyNotFinite, {}, {}}).english(),
              "the fit's parameters or their covariance are not finite");
    EXPECT_EQ(Diagnosis({C::UncertaintyUnseenCombination, {A::word("linear")}, {}}).english(),
              std::string("a combination of the ") + "linear" +
                  " model's parameters is not seen by the data at all (its information is "
                  "zero): its uncertainty is unbounded");
    EXPECT_EQ(Diagnosis({C::UncertaintyNotInvertible,
                         {A::number(0.57735, 'f', 3), A::number(-0.57735, 'f', 3),
                          A::number(0.57735, 'f', 3)},
                         {}})
                  .english(),
              strformat("the fitted model cannot be inverted at 1 g along (%.3f, %.3f, %.3f): its "
                        "calibrated output does not reach there",
                        0.57735, -0.57735, 0.57735));
    EXPECT_EQ(
        Diagnosis({C::UncertaintyNotInvertibleInRange, {A::number(1.2345, 'f', 3)}, {}}).english(),
        strformat("the fitted model cannot be inverted at %.3f g, within the session's range",
                  1.2345));
    // PrecisionUnchecked cites the uncertainty's refusal as it printed it before.
    EXPECT_EQ(Diagnosis({C::PrecisionUnchecked,
                         {A::number(5.0, 'g', 3),
                          A::cite({C::UncertaintyFitNotDeterminedBecause, {A::cite(refusal)}, {}})},
                         {}})
                  .english(),
              "the precision target of 5 mg cannot be checked: the fit is not determined: " +
                  refusal.english());
    for (const bool chosen : {false, true})
        EXPECT_EQ(Diagnosis({chosen ? C::ThermalNoteOrderCvChosen : C::ThermalNoteOrderCv,
                             {A::integer(2), A::number(0.34567, 'g', 3)},
                             {}})
                      .english(),
                  strformat("order %d: cross-validated RMS %.3g mg%s", 2, 0.34567,
                            chosen ? " (chosen)" : ""));
    EXPECT_EQ(
        Diagnosis({C::ThermalNoteShortStretches, {A::integer(3)}, {}}).english(),
        strformat("%zu still stretch(es) shorter than two blocks were left out", std::size_t{3}));
    EXPECT_EQ(
        Diagnosis({C::ThermalNoteReferenceFromBase, {A::number(23.456, 'f', 2)}, {}}).english(),
        strformat("reference temperature %.2f °C: the mean of the base calibration's "
                  "rests, where it holds",
                  23.456));
    EXPECT_EQ(Diagnosis({C::ThermalNoteReferenceSoakMean, {}, {}}).english(),
              "the base calibration does not record its temperature: the reference is the "
              "soak's mean temperature, so the compensation is right only if the calibration "
              "was made there");
}

} // namespace tst_diagnosis
