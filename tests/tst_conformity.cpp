// The statement of conformity with the datasheet (core/calib/conformity.h): the three outcomes
// of the decision rule at and around their edges, and the figures a statement judges.
#include "core/calib/conformity.h"
#include "core/model/constants.h"
#include "core/parts/parts.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_conformity {

using namespace accelcal;

TEST(Conformity, IntervalInsideOutsideOrAcrossTheLimit)
{
    // ±2 limit: the interval value ± U decides, on either side of zero alike.
    for (double sign : {1.0, -1.0}) {
        EXPECT_EQ(decideConformity(sign * 1.0, 0.5, 2.0), Conformity::Conforms);
        EXPECT_EQ(decideConformity(sign * 1.5, 0.5, 2.0), Conformity::Conforms); // touches: inside
        EXPECT_EQ(decideConformity(sign * 1.8, 0.5, 2.0), Conformity::Indeterminate);
        EXPECT_EQ(decideConformity(sign * 2.2, 0.5, 2.0), Conformity::Indeterminate);
        EXPECT_EQ(decideConformity(sign * 2.5, 0.5, 2.0), Conformity::Indeterminate); // touches
        EXPECT_EQ(decideConformity(sign * 2.6, 0.5, 2.0), Conformity::DoesNotConform);
    }
    // A value inside the limit whose U reaches over it is not called conforming (the measured
    // value alone would say it is), and one outside whose U reaches back is not called failing.
    EXPECT_EQ(decideConformity(1.9, 0.2, 2.0), Conformity::Indeterminate);
    EXPECT_EQ(decideConformity(2.1, 0.2, 2.0), Conformity::Indeterminate);
    // Without an uncertainty (U = 0) the rule is the measured value's.
    EXPECT_EQ(decideConformity(2.0, 0.0, 2.0), Conformity::Conforms);
    EXPECT_EQ(decideConformity(2.0001, 0.0, 2.0), Conformity::DoesNotConform);
    // Nothing can be said without a finite U or value.
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(decideConformity(0.1, inf, 2.0), Conformity::Indeterminate);
    EXPECT_EQ(decideConformity(0.1, std::nan(""), 2.0), Conformity::Indeterminate);
    EXPECT_EQ(decideConformity(0.1, -0.1, 2.0), Conformity::Indeterminate);
    EXPECT_EQ(decideConformity(std::nan(""), 0.1, 2.0), Conformity::Indeterminate);

    EXPECT_EQ(worst(Conformity::Conforms, Conformity::Indeterminate), Conformity::Indeterminate);
    EXPECT_EQ(worst(Conformity::DoesNotConform, Conformity::Indeterminate),
              Conformity::DoesNotConform);
    EXPECT_EQ(worst(Conformity::Conforms, Conformity::Conforms), Conformity::Conforms);
}

/// Figures of a made-up part: every limited figure at a tenth of its limit with σ = 1 % of it.
DatasheetFigures goodPart(bool quadratic)
{
    DatasheetFigures d;
    d.valid = true;
    d.hasNominal = true;
    d.quadratic = quadratic;
    d.nominalScale = 16384.0;
    d.limits = datasheetLimits("mpu6050");
    EXPECT_TRUE(d.limits.has_value());
    auto set = [](Figure &f, double limit) {
        f.limit = limit;
        f.value = 0.1 * limit;
        f.sigma = 0.01 * limit;
    };
    for (int i = 0; i < 3; ++i) {
        AxisFigures &a = d.axis[static_cast<std::size_t>(i)];
        a.sensitivity = {16384.0, 1.0, 0.0, false}; // no limit: not judged
        set(a.deviationPct, 3.0);
        set(a.offsetMg, 50.0);
        a.crossTo = i == 0 ? std::array<int, 2>{1, 2}
                           : (i == 1 ? std::array<int, 2>{0, 2} : std::array<int, 2>{0, 1});
        set(a.crossPct[0], 2.0);
        set(a.crossPct[1], 2.0);
        set(a.nonlinearityUgPerG2, 5000.0);
    }
    return d;
}

TEST(Conformity, StatementJudgesEveryLimitedFigureAndTakesTheWorst)
{
    DatasheetFigures d = goodPart(false);
    ConformityStatement s = conformityStatement(d, 2.0);
    ASSERT_TRUE(s.stated) << s.why;
    // Per axis: deviation, offset and two cross-axis figures; no nonlinearity for a linear model.
    EXPECT_EQ(s.figures.size(), 12u);
    EXPECT_EQ(s.overall, Conformity::Conforms);
    EXPECT_EQ(s.count(Conformity::Conforms), 12);
    EXPECT_EQ(s.figures[0].key, "sensitivity_deviation_pct");
    EXPECT_DOUBLE_EQ(s.figures[0].expandedU, 2.0 * 0.03); // U = k·σ
    EXPECT_EQ(s.figures[2].key, "cross_axis_pct");
    EXPECT_EQ(s.figures[2].crossTo, 1);
    EXPECT_EQ(conformityStatement(goodPart(true), 2.0).figures.size(), 15u);

    // The y offset at -49 ± 1.2 mg (σ 0.6, k = 2) reaches over ±50 mg: indeterminate, and so is
    // the whole statement; with k = 1 the same figure conforms.
    d.axis[1].offsetMg.value = -49.0;
    d.axis[1].offsetMg.sigma = 0.6;
    s = conformityStatement(d, 2.0);
    EXPECT_EQ(s.overall, Conformity::Indeterminate);
    EXPECT_EQ(s.count(Conformity::Indeterminate), 1);
    EXPECT_EQ(conformityStatement(d, 1.0).overall, Conformity::Conforms);
    // A cross-axis figure wholly outside its limit: the part does not conform.
    d.axis[2].crossPct[1].value = 2.5;
    s = conformityStatement(d, 2.0);
    EXPECT_EQ(s.overall, Conformity::DoesNotConform);
    EXPECT_EQ(s.count(Conformity::DoesNotConform), 1);
    EXPECT_EQ(s.count(Conformity::Indeterminate), 1);

    // No statement without limits, figures or uncertainties, each saying why.
    d.limits.reset();
    EXPECT_FALSE(conformityStatement(d, 2.0).stated);
    EXPECT_NE(conformityStatement(d, 2.0).why.find("no known part"), std::string::npos);
    EXPECT_FALSE(conformityStatement(goodPart(false), 2.0, false).stated);
    DatasheetFigures broken;
    broken.problem = {DiagnosisCode::DatasheetTSingular, {}, {}};
    EXPECT_NE(conformityStatement(broken, 2.0).why.find("T is singular"), std::string::npos);
}

TEST(Conformity, FiguresOfARealModelCarryTheDatasheetLimits)
{
    // A linear MPU-6050-like model with a known covariance: the statement judges the figures
    // datasheetFigures() gives, with the part's limits and U = 2σ of its propagated σ.
    const Mat3 T = kStandardGravity / 16300.0 * Mat3::Identity();
    const Vec3 b(0.05, -0.02, 0.1);
    const SensorModel m =
        SensorModel::fromBlocks(ModelKind::Linear, T, Mat3::Zero(), Mat3::Zero(), b);
    Mat30 cov = Mat30::Zero();
    for (int k = 0; k < 30; ++k)
        cov(k, k) = 1e-12;
    for (int r = 0; r < 3; ++r) // b (column 9, column-major): 2 mg of σ
        cov(9 * 3 + r, 9 * 3 + r) = std::pow(2e-3 * kStandardGravity, 2);
    SessionInfo session;
    session.gravity = kStandardGravity;
    session.nominalScale = 16384.0;
    session.part = "mpu6050";
    const DatasheetFigures d = datasheetFigures(m, cov, session);
    ASSERT_TRUE(d.valid) << d.problem;
    const ConformityStatement s = conformityStatement(d, 2.0);
    ASSERT_TRUE(s.stated) << s.why;
    EXPECT_EQ(s.figures.size(), 12u);
    for (const FigureConformity &f : s.figures)
        if (f.key == "zero_g_offset_mg") {
            const Figure &o = d.axis[static_cast<std::size_t>(f.axis)].offsetMg;
            EXPECT_DOUBLE_EQ(f.value, o.value);
            EXPECT_NEAR(f.expandedU, 4.0, 0.05); // 2 × 2 mg
            EXPECT_DOUBLE_EQ(f.limit, o.limit);
        }
    EXPECT_EQ(s.overall, Conformity::Conforms) << s.figures.size();
}

} // namespace tst_conformity
