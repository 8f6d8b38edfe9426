// The change between two calibrations of one sensor (core/calib/calibration_change.h): figures
// with known differences give the exact Δ, σ, z and verdict, and an incompatible pair is refused
// naming what differs.
#include "core/calib/calibration_change.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_calibration_change {

using namespace accelcal;

Figure fig(double value, double sigma)
{
    Figure f;
    f.value = value;
    f.sigma = sigma;
    return f;
}

/// Figures of a part with a nominal scale of 16384 LSB/g, every figure 1 ± 1 but those set after.
DatasheetFigures figures(bool quadratic = false)
{
    DatasheetFigures d;
    d.valid = true;
    d.hasNominal = true;
    d.nominalScale = 16384.0;
    d.quadratic = quadratic;
    for (int i = 0; i < 3; ++i) {
        AxisFigures &a = d.axis[static_cast<std::size_t>(i)];
        a.sensitivity = fig(16384.0, 2.0);
        a.deviationPct = fig(0.0, 0.01);
        a.offsetMg = fig(0.0, 1.0);
        a.crossTo = i == 0   ? std::array<int, 2>{1, 2}
                    : i == 1 ? std::array<int, 2>{0, 2}
                             : std::array<int, 2>{0, 1};
        a.crossPct = {fig(0.1, 0.05), fig(-0.1, 0.05)};
        a.nonlinearityUgPerG2 = fig(100.0, 50.0);
    }
    return d;
}

CalibrationRecord record(const std::string &name, const DatasheetFigures &d)
{
    CalibrationRecord r;
    r.name = name;
    r.sensorId = "MPU-7";
    r.units = "counts";
    r.figures = d;
    r.worstU = WorstUncertainty{3.0, 2.0, "z"};
    return r;
}

const FigureChange &find(const CalibrationChange &c, const std::string &figure,
                         const std::string &axis)
{
    for (const FigureChange &f : c.figures)
        if (f.figure == figure && f.axis == axis)
            return f;
    throw std::runtime_error("no " + figure + " " + axis);
}

TEST(CalibrationChange, KnownDifferencesGiveTheirDeltaSigmaZAndVerdict)
{
    DatasheetFigures a = figures(), b = figures();
    // zero-g x: 10 ± 3 mg, then 19 ± 4 mg: Δ = +9, σ = 5 (3-4-5), z = 1.8.
    a.axis[0].offsetMg = fig(10.0, 3.0);
    b.axis[0].offsetMg = fig(19.0, 4.0);
    // sensitivity deviation z: 0.10 ± 0.03 %, then -0.30 ± 0.04 %: Δ = -0.40, σ = 0.05, z = 8.
    a.axis[2].deviationPct = fig(0.10, 0.03);
    b.axis[2].deviationPct = fig(-0.30, 0.04);
    // sensitivity y: 16384 ± 6, then 16359 ± 8: Δ = -25, σ = 10, z = 2.5.
    a.axis[1].sensitivity = fig(16384.0, 6.0);
    b.axis[1].sensitivity = fig(16359.0, 8.0);
    CalibrationRecord ra = record("A.json", a), rb = record("B.json", b);
    rb.worstU = WorstUncertainty{2.5, 2.0, "x"};
    ASSERT_EQ(whyNotComparable(ra, rb), "");
    const CalibrationChange c = compareCalibrations(ra, rb);

    const FigureChange &zero = find(c, "zero-g", "x");
    EXPECT_DOUBLE_EQ(zero.delta, 9.0);
    EXPECT_DOUBLE_EQ(zero.sigma, 5.0);
    EXPECT_DOUBLE_EQ(zero.z, 1.8);
    EXPECT_EQ(zero.verdict, ChangeVerdict::NotSignificant);
    EXPECT_EQ(zero.unit, "mg");
    EXPECT_EQ(formatChange(zero), "zero-g x moved +9.0 ± 5.0 mg (1.8σ): not significant");

    const FigureChange &dev = find(c, "sensitivity deviation", "z");
    EXPECT_NEAR(dev.delta, -0.40, 1e-15);
    EXPECT_NEAR(dev.sigma, 0.05, 1e-15);
    EXPECT_NEAR(dev.z, 8.0, 1e-12);
    EXPECT_EQ(dev.verdict, ChangeVerdict::Changed);
    EXPECT_EQ(formatChange(dev),
              "sensitivity deviation z moved -0.400 ± 0.050 % (8σ): the part has changed");

    const FigureChange &sens = find(c, "sensitivity", "y");
    EXPECT_DOUBLE_EQ(sens.delta, -25.0);
    EXPECT_DOUBLE_EQ(sens.sigma, 10.0);
    EXPECT_DOUBLE_EQ(sens.z, 2.5);
    EXPECT_EQ(sens.verdict, ChangeVerdict::PossiblyChanged);
    EXPECT_EQ(formatChange(sens), "sensitivity y moved -25 ± 10 LSB/g (2.5σ): possibly changed");

    // An unchanged figure: Δ 0, z 0.
    const FigureChange &cross = find(c, "cross-axis", "x→y");
    EXPECT_EQ(cross.delta, 0.0);
    EXPECT_DOUBLE_EQ(cross.sigma, std::hypot(0.05, 0.05));
    EXPECT_EQ(cross.z, 0.0);
    EXPECT_EQ(cross.unit, "%");

    // Linear models with a nominal scale: sensitivity, deviation, zero-g and two cross-axis per
    // axis, no nonlinearity.
    EXPECT_EQ(c.figures.size(), 15u);
    EXPECT_FALSE(c.nonlinearityCompared);
    EXPECT_EQ(c.count(ChangeVerdict::Changed), 1);
    EXPECT_EQ(c.count(ChangeVerdict::PossiblyChanged), 1);
    EXPECT_EQ(c.count(ChangeVerdict::NotSignificant), 13);
    EXPECT_EQ(formatWorstUChange(c, "A.json", "B.json"),
              "U(k=2) worst at 1 g: 3.00 mg (z) → 2.50 mg (x), -0.50 mg");
    const std::string text = formatCalibrationChange(c, ra, rb);
    EXPECT_NE(text.find("change from A.json to B.json (B − A ± the 1σ of the change"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("  zero-g x moved +9.0 ± 5.0 mg (1.8σ): not significant\n"),
              std::string::npos);
    EXPECT_NE(text.find("nonlinearity: not compared"), std::string::npos);
    EXPECT_NE(text.find("15 figures: 13 not significant, 1 possibly changed, 1 changed"),
              std::string::npos);
    EXPECT_EQ(text.find("NOT A VALID"), std::string::npos);
}

TEST(CalibrationChange, VerdictBoundariesAndAZeroSigma)
{
    EXPECT_EQ(verdictFor(1.999), ChangeVerdict::NotSignificant);
    EXPECT_EQ(verdictFor(2.0), ChangeVerdict::PossiblyChanged);
    EXPECT_EQ(verdictFor(2.999), ChangeVerdict::PossiblyChanged);
    EXPECT_EQ(verdictFor(3.0), ChangeVerdict::Changed);
    EXPECT_EQ(describe(ChangeVerdict::Changed), "the part has changed");
    const FigureChange exact =
        figureChange("zero-g", "zero_g_offset_mg", "x", "mg", fig(1.0, 0.0), fig(2.0, 0.0));
    EXPECT_TRUE(std::isinf(exact.z));
    EXPECT_EQ(exact.verdict, ChangeVerdict::Changed);
    EXPECT_EQ(formatChange(exact),
              "zero-g x moved +1.000 ± 0.000 mg (σ = 0): the part has changed");
    const FigureChange same =
        figureChange("zero-g", "zero_g_offset_mg", "x", "mg", fig(1.0, 0.0), fig(1.0, 0.0));
    EXPECT_EQ(same.z, 0.0);
    EXPECT_EQ(same.verdict, ChangeVerdict::NotSignificant);
}

TEST(CalibrationChange, NonlinearityOnlyWhenBothAreQuadraticAndForcedFilesAreMarked)
{
    DatasheetFigures qa = figures(true), qb = figures(true);
    qb.axis[1].nonlinearityUgPerG2 = fig(400.0, 50.0); // Δ 300, σ 50√2, z 4.24
    CalibrationRecord a = record("A.json", qa), b = record("B.json", qb);
    b.forced = true;
    CalibrationChange c = compareCalibrations(a, b);
    EXPECT_TRUE(c.nonlinearityCompared);
    EXPECT_EQ(c.figures.size(), 18u);
    const FigureChange &n = find(c, "nonlinearity", "y");
    EXPECT_DOUBLE_EQ(n.delta, 300.0);
    EXPECT_NEAR(n.z, 300.0 / std::hypot(50.0, 50.0), 1e-12);
    EXPECT_EQ(n.unit, "µg/g²");
    EXPECT_NE(formatCalibrationChange(c, a, b).find(
                  "note: B.json was exported with --force: NOT A VALID CALIBRATION"),
              std::string::npos);

    CalibrationRecord linear = record("L.json", figures(false));
    c = compareCalibrations(a, linear);
    EXPECT_FALSE(c.nonlinearityCompared);
    EXPECT_EQ(c.figures.size(), 15u);
}

TEST(CalibrationChange, AnIncompatiblePairIsRefusedNamingTheDifference)
{
    const CalibrationRecord a = record("A.json", figures());
    CalibrationRecord b = record("B.json", figures());
    b.sensorId = "ADXL-1";
    EXPECT_EQ(whyNotComparable(a, b),
              "A.json is of sensor 'MPU-7' and B.json of sensor 'ADXL-1': only calibrations of "
              "one sensor are compared");
    EXPECT_THROW(compareCalibrations(a, b), std::logic_error);
    b = record("B.json", figures());
    b.units = "mg";
    EXPECT_NE(whyNotComparable(a, b).find("A.json is in raw units 'counts' and B.json in 'mg'"),
              std::string::npos);
    b = record("B.json", figures());
    b.figures->nominalScale = 8192.0;
    EXPECT_NE(whyNotComparable(a, b).find(
                  "A.json has a nominal scale of 16384 LSB/g and B.json of 8192 LSB/g"),
              std::string::npos);
    b.figures->hasNominal = false;
    EXPECT_NE(whyNotComparable(a, b).find("A.json has a nominal scale of 16384 LSB/g and B.json "
                                          "none"),
              std::string::npos);
    b = record("B.json", figures());
    b.figures.reset();
    EXPECT_EQ(whyNotComparable(a, b),
              "B.json has no datasheet figures (it was exported before they were kept in the "
              "file): re-export it with this version's fit");
    b = record("B.json", figures());
    b.figures->valid = false;
    b.figures->problem = {DiagnosisCode::DatasheetTSingular, {}, {}};
    EXPECT_EQ(whyNotComparable(a, b),
              "B.json's datasheet figures are not available: T is singular: the model does not "
              "invert");
}

} // namespace tst_calibration_change
