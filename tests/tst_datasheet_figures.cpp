// Datasheet figures (core/calib/datasheet_figures.h, docs/physics.md §6): known truth, σ against a
// Monte Carlo, and the datasheet flags.
#include "core/calib/datasheet_figures.h"
#include "core/calib/estimator.h"
#include "core/calib/planner.h"
#include "core/model/constants.h"
#include "core/sim/sensor_presets.h"
#include "core/sim/session_sim.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_datasheet_figures {

using namespace accelcal;

/// A linear part built forward from its datasheet figures: E = E₀ + M·(f/g), rows of M the
/// sensitive directions times the sensitivity; returned as the calibration f = T·E + b.
SensorModel partFromFigures(const Mat3 &M, const Vec3 &e0)
{
    const Mat3 T = kStandardGravity * M.inverse();
    return SensorModel::fromBlocks(ModelKind::Linear, T, Mat3::Zero(), Mat3::Zero(), -T * e0);
}

/// Raw reading for input `a` (g) along fixture axis `axis`, by inverting the model.
Vec3 rawAt(const SensorModel &m, int axis, double a)
{
    Vec3 e;
    EXPECT_TRUE(invertModel(m, kStandardGravity * a * Vec3::Unit(axis), e, 1e-11));
    return e;
}

TEST(DatasheetFigures, LinearPartBuiltFromKnownFiguresIsRecovered)
{
    // Sensitivities, offsets and geometry chosen, not fitted: x along fixture x, y tilted by δ
    // towards x in the xy plane (non-orthogonality δ), z with cross-axis r1, r2 to x and y.
    const Vec3 s(16400.0, 16300.0, 16500.0);
    const Vec3 offsetG(0.030, -0.020, 0.050);
    const double delta = 0.004, r1 = 0.012, r2 = -0.007;
    Mat3 n;
    n.row(0) = Vec3(1.0, 0.0, 0.0);
    n.row(1) = Vec3(std::sin(delta), std::cos(delta), 0.0) / std::cos(delta);
    n.row(2) = Vec3(r1, r2, 1.0);
    const Mat3 M = s.asDiagonal() * n;
    const Vec3 e0 = offsetG.cwiseProduct(s);
    const DatasheetFigures d =
        datasheetFigures(partFromFigures(M, e0), Mat30::Zero(), kStandardGravity, 16384.0);
    ASSERT_TRUE(d.valid) << d.problem;
    EXPECT_FALSE(d.quadratic);
    for (int i = 0; i < 3; ++i) {
        const AxisFigures &a = d.axis[static_cast<std::size_t>(i)];
        EXPECT_NEAR(a.sensitivity.value, s[i], 1e-6);
        EXPECT_NEAR(a.deviationPct.value, 100.0 * (s[i] / 16384.0 - 1.0), 1e-9);
        EXPECT_NEAR(a.offsetCounts.value, e0[i], 1e-6);
        EXPECT_NEAR(a.offsetMg.value, 1000.0 * offsetG[i], 1e-6);
        EXPECT_EQ(a.sensitivity.sigma, 0.0);
    }
    // cross-axis: y → x is tan δ, z → x r1, z → y r2, the others 0.
    EXPECT_EQ(d.axis[1].crossTo[0], 0);
    EXPECT_NEAR(d.axis[1].crossPct[0].value, 100.0 * std::tan(delta), 1e-9);
    EXPECT_NEAR(d.axis[1].crossMrad[0].value, 1000.0 * delta, 1e-9);
    EXPECT_NEAR(d.axis[2].crossPct[0].value, 100.0 * r1, 1e-9);
    EXPECT_NEAR(d.axis[2].crossPct[1].value, 100.0 * r2, 1e-9);
    EXPECT_NEAR(d.axis[0].crossPct[0].value, 0.0, 1e-9);
    EXPECT_NEAR(d.axis[0].crossPct[1].value, 0.0, 1e-9);
    EXPECT_NEAR(d.axis[1].crossPct[1].value, 0.0, 1e-9);
    // non-orthogonality: xy is δ by construction; zx from the angle between (1,0,0) and z's row.
    EXPECT_NEAR(d.nonOrthogonalityMrad[0].value, 1000.0 * delta, 1e-9);
    const double zx = std::asin(r1 / std::sqrt(1.0 + r1 * r1 + r2 * r2));
    EXPECT_NEAR(d.nonOrthogonalityMrad[2].value, 1000.0 * zx, 1e-9);
    EXPECT_TRUE(d.outside.empty());
}

TEST(DatasheetFigures, QuadraticPartMatchesTheModelSampledAlongEachAxis)
{
    // A drawn MPU-6050 (quadratic, cross-axis, offset): the sensitivity and the nonlinearity
    // against finite differences of the model's inverse at ±1 g along each fixture axis.
    const sim::SensorTruth truth = sim::randomTruth(sim::TruthOptions{}, 7);
    ASSERT_EQ(truth.model.kind, ModelKind::Quadratic);
    const DatasheetFigures d =
        datasheetFigures(truth.model, Mat30::Zero(), kStandardGravity, 16384.0);
    ASSERT_TRUE(d.valid) << d.problem;
    ASSERT_TRUE(d.quadratic);
    Vec3 e0;
    ASSERT_TRUE(invertModel(truth.model, Vec3::Zero(), e0));
    for (int i = 0; i < 3; ++i) {
        const AxisFigures &a = d.axis[static_cast<std::size_t>(i)];
        const double h = 1e-4;
        const double slope = (rawAt(truth.model, i, h)[i] - rawAt(truth.model, i, -h)[i]) / (2 * h);
        EXPECT_NEAR(a.sensitivity.value, slope, 1e-5 * slope);
        EXPECT_NEAR(a.offsetCounts.value, e0[i], 1e-6);
        EXPECT_NEAR(a.offsetMg.value, 1000.0 * e0[i] / slope, 1e-3);
        // u(a) = a − k·a² + O(a³): k = −(u(1) + u(−1)) / 2 up to O(k³).
        const double up = (rawAt(truth.model, i, 1.0)[i] - e0[i]) / a.sensitivity.value;
        const double um = (rawAt(truth.model, i, -1.0)[i] - e0[i]) / a.sensitivity.value;
        const double k = -(up + um) / 2.0;
        EXPECT_GT(std::abs(k), 1e-5) << "the drawn part should have a visible nonlinearity";
        EXPECT_NEAR(a.nonlinearityUgPerG2.value, 1e6 * k, 0.01 * std::abs(1e6 * k) + 0.5);
    }
}

/// The covariance of a real fit (simulated MPU-6050 session), then θ ~ N(θ̂, Σ): the sample σ of
/// every figure against the propagated one. Returns the worst ratio.
double monteCarloRatio(ModelChoice choice, ModelKind expected)
{
    sim::SessionSimOptions o;
    o.op = sim::OperatorKind::Plan;
    o.bench.placementErrorDeg = 0.1;
    o.bench.caliperSigmaMm = 0.02;
    const auto s = sim::simulateSession(recommendedPlan(), o, 41);
    FitOptions fo;
    fo.model = choice;
    const FitResult f = fitSession(s.info, s.samples, fo);
    EXPECT_TRUE(f.determined) << f.refusal;
    EXPECT_EQ(f.model.kind, expected);
    const DatasheetFigures d = datasheetFigures(f.model, f.covariance, kStandardGravity, 16384.0);
    EXPECT_TRUE(d.valid) << d.problem;
    if (!f.determined || !d.valid)
        return 0.0;
    const bool quad = expected == ModelKind::Quadratic;

    const Eigen::SelfAdjointEigenSolver<Mat30> eig(f.covariance);
    const Mat30 root =
        eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
    std::mt19937_64 rng(2026);
    std::normal_distribution<double> n01;
    const int n = 4000;
    std::vector<std::vector<double>> draws; // per figure
    auto flat = [](const DatasheetFigures &x) {
        std::vector<double> v;
        for (const AxisFigures &a : x.axis) {
            v.insert(v.end(), {a.sensitivity.value, a.deviationPct.value, a.offsetCounts.value,
                               a.offsetMg.value, a.crossMrad[0].value, a.crossMrad[1].value,
                               a.nonlinearityUgPerG2.value});
        }
        for (const Figure &g : x.nonOrthogonalityMrad)
            v.push_back(g.value);
        return v;
    };
    std::vector<double> propagated;
    for (const AxisFigures &a : d.axis)
        propagated.insert(propagated.end(),
                          {a.sensitivity.sigma, a.deviationPct.sigma, a.offsetCounts.sigma,
                           a.offsetMg.sigma, a.crossMrad[0].sigma, a.crossMrad[1].sigma,
                           a.nonlinearityUgPerG2.sigma});
    for (const Figure &g : d.nonOrthogonalityMrad)
        propagated.push_back(g.sigma);
    // Sums of the deviations from the figures at θ̂ (no cancellation in Σx² − n·mean²).
    const std::vector<double> centre = flat(d);
    std::vector<double> sum(propagated.size(), 0.0), sum2(propagated.size(), 0.0);
    for (int k = 0; k < n; ++k) {
        Eigen::Matrix<double, 30, 1> z;
        for (int j = 0; j < 30; ++j)
            z[j] = n01(rng);
        SensorModel m = f.model;
        Eigen::Map<Eigen::Matrix<double, 30, 1>>(m.theta.data()) += root * z;
        const DatasheetFigures x = datasheetFigures(m, Mat30::Zero(), kStandardGravity, 16384.0);
        EXPECT_TRUE(x.valid);
        const std::vector<double> v = flat(x);
        for (std::size_t j = 0; j < v.size(); ++j) {
            sum[j] += v[j] - centre[j];
            sum2[j] += (v[j] - centre[j]) * (v[j] - centre[j]);
        }
    }
    double worst = 1.0;
    for (std::size_t j = 0; j < propagated.size(); ++j) {
        const double mean = sum[j] / n;
        const double mc = std::sqrt((sum2[j] / n - mean * mean) * n / (n - 1));
        if (!quad && j % 7 == 6 && j < 21) {
            EXPECT_EQ(propagated[j], 0.0); // the linear model has no nonlinearity
            EXPECT_EQ(mc, 0.0);
            continue;
        }
        EXPECT_GT(propagated[j], 0.0) << "figure " << j;
        const double ratio = mc / propagated[j];
        if (std::abs(ratio - 1.0) > std::abs(worst - 1.0))
            worst = ratio;
        EXPECT_NEAR(ratio, 1.0, 0.10)
            << "figure " << j << ": Monte Carlo σ " << mc << ", propagated " << propagated[j];
    }
    std::printf("%s: Monte Carlo σ / propagated σ, worst of %zu figures: %.3f\n",
                describe(f.variant).c_str(), propagated.size(), worst);
    return worst;
}

TEST(DatasheetFigures, PropagatedSigmaMatchesMonteCarloOfTheFitCovariance)
{
    EXPECT_NEAR(monteCarloRatio(ModelChoice::Auto, ModelKind::Quadratic), 1.0, 0.10);
    EXPECT_NEAR(monteCarloRatio(ModelChoice::Linear, ModelKind::Linear), 1.0, 0.10);
}

TEST(DatasheetFigures, RangeSettingMistakeIsFlaggedAgainstTheDatasheet)
{
    // The part set to ±1 g-equivalent (32768 LSB/g) while the session says 16384: +100 %.
    const auto limits = datasheetLimits("mpu6050");
    ASSERT_TRUE(limits.has_value());
    const DatasheetFigures d = datasheetFigures(SensorModel::ideal(32768.0, kStandardGravity),
                                                Mat30::Zero(), kStandardGravity, 16384.0, limits);
    ASSERT_TRUE(d.valid);
    for (const AxisFigures &a : d.axis) {
        EXPECT_NEAR(a.deviationPct.value, 100.0, 1e-9);
        EXPECT_TRUE(a.deviationPct.outside);
        EXPECT_DOUBLE_EQ(a.deviationPct.limit, 3.0);
        EXPECT_FALSE(a.offsetMg.outside);
    }
    ASSERT_EQ(d.outside.size(), 3u);
    EXPECT_NE(d.outside[0].find("outside the mpu6050 datasheet's ±3 %"), std::string::npos)
        << d.outside[0];
    const std::string text = formatDatasheetFigures(d);
    EXPECT_NE(text.find(kDatasheetAdvice), std::string::npos) << text;
    EXPECT_NE(text.find("OUTSIDE"), std::string::npos);
}

TEST(DatasheetFigures, PartInsideItsLimitsIsNotFlaggedAndEachLimitIsChecked)
{
    const auto limits = datasheetLimits("adxl345");
    ASSERT_TRUE(limits.has_value());
    EXPECT_DOUBLE_EQ(limits->sensitivityTol, 0.10);
    EXPECT_DOUBLE_EQ(limits->offsetTolMg.z(), 250.0);
    EXPECT_DOUBLE_EQ(limits->crossAxisTol, 0.01);
    EXPECT_FALSE(datasheetLimits("ideal").has_value());
    EXPECT_FALSE(datasheetLimits("no-such-part").has_value());

    // At 90 % of every limit: nothing outside; then one figure at a time past its limit.
    const Vec3 s = Vec3::Constant(256.0 * 1.09);
    auto build = [&](double offZmg, double crossXY) {
        Mat3 M = s.asDiagonal();
        M(0, 1) = crossXY * s.x();
        return partFromFigures(M, Vec3(0.0, 0.0, offZmg / 1000.0 * s.z()));
    };
    auto fig = [&](const SensorModel &m) {
        return datasheetFigures(m, Mat30::Zero(), kStandardGravity, 256.0, limits);
    };
    const DatasheetFigures inside = fig(build(225.0, 0.009));
    ASSERT_TRUE(inside.valid);
    EXPECT_TRUE(inside.outside.empty()) << inside.outside.front();
    EXPECT_EQ(formatDatasheetFigures(inside).find(kDatasheetAdvice), std::string::npos);

    const DatasheetFigures offset = fig(build(260.0, 0.009));
    ASSERT_EQ(offset.outside.size(), 1u);
    EXPECT_TRUE(offset.axis[2].offsetMg.outside);
    const DatasheetFigures cross = fig(build(225.0, 0.011));
    ASSERT_EQ(cross.outside.size(), 1u);
    EXPECT_TRUE(cross.axis[0].crossPct[0].outside);
    // Without a nominal scale there is no deviation to check.
    const DatasheetFigures noNominal = datasheetFigures(
        SensorModel::ideal(512.0, kStandardGravity), Mat30::Zero(), kStandardGravity, 0.0, limits);
    EXPECT_FALSE(noNominal.hasNominal);
    EXPECT_TRUE(noNominal.outside.empty());
}

TEST(DatasheetFigures, SingularModelIsNotValid)
{
    SensorModel m = SensorModel::ideal(16384.0, kStandardGravity);
    m.theta(2, 2) = 0.0;
    const DatasheetFigures d = datasheetFigures(m, Mat30::Zero(), kStandardGravity, 16384.0);
    EXPECT_FALSE(d.valid);
    EXPECT_NE(formatDatasheetFigures(d).find("not available"), std::string::npos);
}

TEST(DatasheetFigures, PinnedModelCarriesItsSphereConventionIntoOffsetAndNonlinearity)
{
    // The pinned quadratic model sets the isotropic part of S to 0: c_r·(|u|² − 1) per output,
    // of 1σ sphereConventionSigma, is invisible at 1 g but shifts f at 0 g by −c_r·(1 − |u₀|²),
    // so the zero-g offset in g by about c_r / g and each on-axis quadratic coefficient by c_r / g.
    sim::SessionSimOptions o;
    o.op = sim::OperatorKind::Plan;
    o.bench.placementErrorDeg = 0.1;
    const auto s = sim::simulateSession(recommendedPlan(), o, 43);
    const FitResult f = fitSession(s.info, s.samples, FitOptions{});
    ASSERT_TRUE(f.determined) << f.refusal;
    ASSERT_EQ(f.variant, ModelVariant::QuadraticSpherePinned);
    ASSERT_GT(f.sphereConventionSigma, 0.0);
    const DatasheetFigures bare =
        datasheetFigures(f.model, f.covariance, kStandardGravity, 16384.0);
    const DatasheetFigures full =
        datasheetFigures(f.model, figuresCovariance(f), kStandardGravity, 16384.0);
    ASSERT_TRUE(bare.valid && full.valid);
    const double c = f.sphereConventionSigma;
    for (std::size_t i = 0; i < 3; ++i) {
        const Vec3 u0 = f.normalization.normalise(Vec3(bare.axis[0].offsetCounts.value,
                                                       bare.axis[1].offsetCounts.value,
                                                       bare.axis[2].offsetCounts.value));
        const double extraMg = 1000.0 * c / kStandardGravity * (1.0 - u0.squaredNorm());
        const double s0 = bare.axis[i].offsetMg.sigma;
        EXPECT_NEAR(full.axis[i].offsetMg.sigma, std::hypot(s0, extraMg),
                    0.05 * full.axis[i].offsetMg.sigma)
            << "axis " << i;
        const double extraK = 1e6 * c / kStandardGravity;
        const double k0 = bare.axis[i].nonlinearityUgPerG2.sigma;
        EXPECT_NEAR(full.axis[i].nonlinearityUgPerG2.sigma, std::hypot(k0, extraK),
                    0.05 * full.axis[i].nonlinearityUgPerG2.sigma)
            << "axis " << i;
        // The slope at E₀ moves a little too (through u₀ and the shift of E₀ along the fitted A
        // and S): more uncertain, but by far less than the offset.
        EXPECT_GE(full.axis[i].sensitivity.sigma, bare.axis[i].sensitivity.sigma);
        EXPECT_LE(full.axis[i].sensitivity.sigma, 1.2 * bare.axis[i].sensitivity.sigma)
            << "axis " << i;
    }
    // Not pinned: the fit's covariance as it is.
    FitOptions lin;
    lin.model = ModelChoice::Linear;
    const FitResult l = fitSession(s.info, s.samples, lin);
    ASSERT_TRUE(l.determined);
    EXPECT_TRUE(figuresCovariance(l) == l.covariance);
}

TEST(DatasheetFigures, NonOrthogonalityIsNinetyDegreesMinusTheAngleBetweenTheAxes)
{
    const double delta = 0.01; // rad
    const Vec3 x(2.0, 0.0, 0.0), y(std::sin(delta), std::cos(delta), 0.0);
    EXPECT_NEAR(nonOrthogonalityRad(x, 3.0 * y), delta, 1e-15); // lengths do not matter
    EXPECT_NEAR(nonOrthogonalityRad(x, Vec3(-std::sin(delta), std::cos(delta), 0.0)), -delta,
                1e-15); // wider than 90°: negative
    EXPECT_DOUBLE_EQ(nonOrthogonalityRad(x, Vec3::UnitZ()), 0.0);
}

TEST(PartCatalogue, EverySimulatedPartIsDrawnInsideTheCataloguesFigures)
{
    // The calibration judges a result by the catalogue (core/parts/parts.h) and the simulator
    // draws its parts from it: the two must hold the same figures, part for part.
    std::vector<std::string> presets;
    for (const sim::SensorPreset &p : sim::sensorPresets())
        presets.push_back(p.name);
    ASSERT_EQ(presets.size(), partCatalogue().size() + 1); // and "ideal", which is no part
    EXPECT_EQ(presets.back(), "ideal");
    EXPECT_EQ(partCatalogue().front().name, "mpu6050"); // the default first
    for (const PartDatasheet &part : partCatalogue()) {
        SCOPED_TRACE(part.name);
        sim::SensorPreset p;
        ASSERT_TRUE(sim::sensorPreset(part.name, p));
        EXPECT_EQ(p.truth.unitsPerG, part.unitsPerG);
        EXPECT_EQ(p.truth.offsetTolG, part.offsetTolG);
        EXPECT_EQ(p.truth.sensitivityTol, part.sensitivityTol);
        EXPECT_EQ(p.truth.crossAxisTol, part.crossAxisTol);
        EXPECT_EQ(p.truth.nonlinearityMps2PerG2, part.nonlinearityMps2PerG2);
        EXPECT_EQ(p.truth.noise, part.noise);
        EXPECT_EQ(p.truth.offsetDriftTolGPerC, part.offsetDriftTolGPerC);
        EXPECT_EQ(p.truth.reportsTemperature, part.reportsTemperature);
        EXPECT_EQ(findPart(part.name), &part);
        const auto limits = datasheetLimits(part.name);
        ASSERT_TRUE(limits.has_value());
        EXPECT_EQ(limits->offsetTolMg, 1000.0 * part.offsetTolG);
        EXPECT_GT(limits->quadraticTolPerG, 0.0);
    }
    // The MPU-6050's figures as its datasheet states them (rev. 3.4, §6.2).
    const PartDatasheet *mpu = findPart("mpu6050");
    ASSERT_NE(mpu, nullptr);
    EXPECT_EQ(mpu->unitsPerG, 16384.0);
    EXPECT_NEAR(mpu->noise, 65.536, 1e-9); // 4 mg rms at 100 Hz
    EXPECT_EQ(mpu->offsetTolG, Vec3(0.050, 0.050, 0.080));
    EXPECT_EQ(findPart("ideal"), nullptr);
}

} // namespace tst_datasheet_figures
