// The static page's hand edits (core/calib/interval_edit.h) without widgets: spans snap to the
// samples inside them, the order and disjointness of the intervals are kept, and every refused
// edit leaves the intervals as they were and names its reason (and the interval overlapped).
#include "core/calib/interval_edit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_interval_edit {

using namespace accelcal;

/// 10 s at 100 Hz; sample i reads (i, 2i, −i) raw units, so a mean names its samples.
SampleSeries ramp()
{
    SampleSeries s;
    for (int i = 0; i < 1000; ++i)
        s.push(0.01 * i, Vec3(i, 2.0 * i, -i));
    return s;
}

/// Intervals over samples [100, 200) and [500, 600), the first the initial rest.
std::vector<StaticInterval> twoIntervals(const SampleSeries &s)
{
    std::vector<StaticInterval> v{makeInterval(s, 100, 200), makeInterval(s, 500, 600)};
    v[0].initialRest = true;
    return v;
}

bool sameIntervals(const std::vector<StaticInterval> &a, const std::vector<StaticInterval> &b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (a[k].begin != b[k].begin || a[k].end != b[k].end ||
            a[k].initialRest != b[k].initialRest || a[k].mean != b[k].mean)
            return false;
    return true;
}

TEST(IntervalEdit, ASpanSnapsToTheSamplesInsideItsEdges)
{
    const SampleSeries s = ramp();
    // 3.004 s lies between samples 300 (3.00 s) and 301; 3.996 s between 399 and 400.
    const SpanCheck c = checkSpan(s, {}, 3.004, 3.996);
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(c.begin, 301u);
    EXPECT_EQ(c.end, 400u); // [301, 400): the last sample inside is 399
    // Edges on samples include them.
    const SpanCheck d = checkSpan(s, {}, 3.0, 4.0);
    EXPECT_EQ(d.begin, 300u);
    EXPECT_EQ(d.end, 401u);
}

TEST(IntervalEdit, InsertKeepsTimeOrderAndTheMeanIsThatOfTheSamplesInside)
{
    const SampleSeries s = ramp();
    std::vector<StaticInterval> v = twoIntervals(s);
    std::size_t index = 99;
    ASSERT_TRUE(insertInterval(s, v, 3.0, 3.99, index).ok());
    EXPECT_EQ(index, 1u);
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[1].begin, 300u);
    EXPECT_EQ(v[1].end, 400u);
    // Independent: the mean of i over 300…399 is 349.5.
    EXPECT_NEAR(v[1].mean.x(), 349.5, 1e-9);
    EXPECT_NEAR(v[1].mean.y(), 699.0, 1e-9);
    EXPECT_FALSE(v[1].initialRest);
    EXPECT_TRUE(v[0].initialRest);
    ASSERT_TRUE(insertInterval(s, v, 8.0, 9.0, index).ok());
    EXPECT_EQ(index, 3u);
    ASSERT_TRUE(insertInterval(s, v, 0.0, 0.5, index).ok());
    EXPECT_EQ(index, 0u);
    for (std::size_t k = 1; k < v.size(); ++k)
        EXPECT_LE(v[k - 1].end, v[k].begin) << k;
}

TEST(IntervalEdit, MovingEdgesKeepsTheRestMarkAndThePlace)
{
    const SampleSeries s = ramp();
    std::vector<StaticInterval> v = twoIntervals(s);
    ASSERT_TRUE(moveIntervalEdges(s, v, 0, 0.5, 2.5).ok());
    EXPECT_EQ(v[0].begin, 50u);
    EXPECT_EQ(v[0].end, 251u);
    EXPECT_TRUE(v[0].initialRest);
    EXPECT_NEAR(v[0].mean.z(), -150.0, 1e-9); // mean of −i over 50…250
    // The interval may move over its own old samples (it ignores itself).
    ASSERT_TRUE(moveIntervalEdges(s, v, 1, 4.5, 5.5).ok());
    EXPECT_EQ(v[1].begin, 450u);
}

TEST(IntervalEdit, RefusedEditsNameTheirReasonAndChangeNothing)
{
    const SampleSeries s = ramp();
    const std::vector<StaticInterval> before = twoIntervals(s);
    std::vector<StaticInterval> v = before;
    std::size_t index = 7;
    const double nan = std::numeric_limits<double>::quiet_NaN();

    EXPECT_EQ(insertInterval(s, v, 4.0, 3.0, index).problem, SpanProblem::EndNotAfterBegin);
    EXPECT_EQ(insertInterval(s, v, 4.0, 4.0, index).problem, SpanProblem::EndNotAfterBegin);
    EXPECT_EQ(insertInterval(s, v, nan, 4.0, index).problem, SpanProblem::EndNotAfterBegin);
    EXPECT_EQ(insertInterval(s, v, 3.0, nan, index).problem, SpanProblem::EndNotAfterBegin);
    // One sample (3.00 s) or none (between samples, or after the recording).
    EXPECT_EQ(insertInterval(s, v, 2.999, 3.001, index).problem, SpanProblem::FewerThanTwoSamples);
    EXPECT_EQ(insertInterval(s, v, 3.001, 3.009, index).problem, SpanProblem::FewerThanTwoSamples);
    EXPECT_EQ(insertInterval(s, v, 20.0, 30.0, index).problem, SpanProblem::FewerThanTwoSamples);
    const SpanCheck over = insertInterval(s, v, 5.99, 7.0, index); // shares sample 599
    EXPECT_EQ(over.problem, SpanProblem::Overlaps);
    EXPECT_EQ(over.overlapped, 1u);
    // A move that would cross its neighbour overlaps it.
    const SpanCheck cross = moveIntervalEdges(s, v, 0, 1.0, 7.0);
    EXPECT_EQ(cross.problem, SpanProblem::Overlaps);
    EXPECT_EQ(cross.overlapped, 1u);
    EXPECT_EQ(moveIntervalEdges(s, v, 2, 8.0, 9.0).problem, SpanProblem::NoInterval);
    EXPECT_EQ(index, 7u);
    EXPECT_TRUE(sameIntervals(v, before));
}

TEST(IntervalEdit, AnEmptyRecordingHasNoSpan)
{
    const SampleSeries empty;
    std::vector<StaticInterval> v;
    std::size_t index = 0;
    EXPECT_EQ(insertInterval(empty, v, 0.0, 1.0, index).problem, SpanProblem::FewerThanTwoSamples);
    EXPECT_TRUE(v.empty());
}

} // namespace tst_interval_edit
