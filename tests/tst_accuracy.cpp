// The accuracy matrix's properties (core/sim/accuracy.h) on a few seeds per cell of the default
// part, the MPU-6050: no wrong export in any cell, most gentle trials accepted, and the stated σ
// covering the truth. The full matrix, 30 seeds per cell and every part, is the benchmark
// bench_accuracy (docs/guide.md, "Sensors, operators and the accuracy matrix").
#include "core/sim/accuracy.h"

#include <gtest/gtest.h>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_accuracy {

using namespace accelcal;
using namespace accelcal::sim;

TEST(Accuracy, NoCellOfTheDefaultPartExportsAWrongCalibration)
{
    double in1 = 0.0, in2 = 0.0;
    int exported = 0, accepted = 0, trials = 0;
    for (OperatorKind op : {OperatorKind::Gentle, OperatorKind::Brisk, OperatorKind::Rough})
        for (double place : {0.1, 0.3, 0.8})
            for (std::uint64_t seed = 1; seed <= 4; ++seed) {
                const AccuracyOutcome o = runAccuracyCase({"mpu6050", op, place, seed});
                SCOPED_TRACE(operatorName(op) + " " + std::to_string(place) + "° seed " +
                             std::to_string(seed));
                EXPECT_FALSE(o.wrong) << o.why;
                EXPECT_TRUE(o.determined) << o.why;
                // An imprecise fixture is no reason to refuse (docs/physics.md, "Consistency").
                EXPECT_EQ(o.why.find("the fixture places the sensor"), std::string::npos) << o.why;
                if (op == OperatorKind::Gentle) {
                    accepted += o.accepted;
                    trials += o.trials;
                }
                if (o.exported && place < 0.5) {
                    in1 += o.within1;
                    in2 += o.within2;
                    ++exported;
                }
            }
    EXPECT_GE(accepted, 0.95 * trials);
    ASSERT_GT(exported, 10);
    EXPECT_GT(in1 / exported, 0.60);
    EXPECT_LT(in1 / exported, 0.78);
    EXPECT_GT(in2 / exported, 0.90);
    EXPECT_LT(in2 / exported, 0.99);
}

TEST(Accuracy, AJudgeOfAPerfectFitFindsNoError)
{
    // The judge itself: the truth judged against itself has zero MSE and no error over σ.
    FitResult f;
    f.determined = true;
    f.model = SensorModel::ideal(16384.0, 9.80665);
    f.staticModelErrorMps2 = 1e-3;
    const AccuracyOutcome o = judgeAgainstTruth(f, f.model, 9.80665, 1);
    EXPECT_LT(o.mse.maxCoeff(), 1e-20);
    EXPECT_DOUBLE_EQ(o.within1, 1.0);
    // A fit off by 0.01 m/s² in b_x with σ 0.001: every x error is 10σ.
    FitResult off = f;
    off.model.theta(0, 9) += 0.01;
    const AccuracyOutcome w = judgeAgainstTruth(off, f.model, 9.80665, 1);
    EXPECT_NEAR(w.mse.x(), 1e-4, 1e-9);
    EXPECT_NEAR(w.worstZ, 10.0, 1e-6);
}

} // namespace tst_accuracy
