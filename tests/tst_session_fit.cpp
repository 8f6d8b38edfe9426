// The session fit use case (core/usecase/session_fit.h) in plain C++, as `accelcal fit`, `plan
// --session` and the wizard's fit page call it: on simulated sessions with known truth, what it
// returns is what its parts give when called by hand, the truth is recovered, an undetermined
// fit ranks what to do next, and a bad request or a trial counted twice is refused in words.
#include "core/base/input_error.h"
#include "core/calib/datasheet_figures.h"
#include "core/calib/expanded_uncertainty.h"
#include "core/calib/plan.h"
#include "core/sim/session_sim.h"
#include "core/usecase/session_fit.h"

#include <gtest/gtest.h>

#include <string>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_session_fit {

using namespace accelcal;

std::string refusalOf(const sim::SimulatedSession &s, const SessionFitRequest &r)
{
    try {
        runSessionFit(s.info, s.samples, "s.json", r);
    } catch (const InputError &e) {
        return e.what();
    }
    return {};
}

TEST(SessionFit, ANoiseFreeSessionIsRecoveredWithItsUncertaintyAndFiguresAsTheirOwnFunctionsGive)
{
    sim::SessionSimOptions opt = sim::noiseFreeOptions();
    opt.truth.quadratic = false;
    const auto s = sim::simulateSession(recommendedPlan(), opt, 31);
    SessionFitRequest r;
    r.fit.model = ModelChoice::Linear;
    const SessionFitOutcome o = runSessionFit(s.info, s.samples, "s.json", r);
    ASSERT_TRUE(o.fit.determined) << o.fit.refusal;
    EXPECT_TRUE(o.warnings.empty());
    EXPECT_TRUE(o.fit.undetermined.empty());
    EXPECT_TRUE(o.next.empty()); // nothing left undetermined: nothing to rank
    EXPECT_FALSE(o.joint);
    // The truth, to the noise-free bound of the estimator's own tests.
    const double t = s.truth.model.T().cwiseAbs().maxCoeff();
    EXPECT_LT((o.fit.model.T() - s.truth.model.T()).cwiseAbs().maxCoeff(), 1e-9 * t);
    EXPECT_LT((o.fit.model.b() - s.truth.model.b()).norm(), 1e-8 * s.truth.model.b().norm());
    // U and the figures are those their functions give for this fit and these samples.
    ASSERT_TRUE(o.uncertainty);
    const ExpandedUncertainty u = expandedUncertainty(o.fit, s.samples);
    EXPECT_EQ(o.uncertainty->valid, u.valid);
    for (int a = 0; a < 3; ++a) {
        EXPECT_DOUBLE_EQ(o.uncertainty->oneG.axis[a].worstMps2, u.oneG.axis[a].worstMps2);
        EXPECT_DOUBLE_EQ(o.uncertainty->oneG.axis[a].rmsMps2, u.oneG.axis[a].rmsMps2);
    }
    ASSERT_TRUE(o.figures && o.figures->valid) << (o.figures ? o.figures->problem.english() : "");
    const DatasheetFigures d = datasheetFigures(o.fit.model, figuresCovariance(o.fit), s.info);
    for (int a = 0; a < 3; ++a) {
        EXPECT_DOUBLE_EQ(o.figures->axis[a].sensitivity.value, d.axis[a].sensitivity.value);
        EXPECT_DOUBLE_EQ(o.figures->axis[a].offsetMg.value, d.axis[a].offsetMg.value);
    }
}

TEST(SessionFit, OneFaceAloneIsUndeterminedAndTheNextPlacementsAreRankedBestFirst)
{
    // The first face's four slides: the other axes' scale is not seen.
    const std::vector<PlannedTrial> all = recommendedPlan();
    const std::vector<PlannedTrial> plan(all.begin(), all.begin() + 4);
    const auto s = sim::simulateSession(plan, sim::noiseFreeOptions(), 32);
    const SessionFitOutcome o = runSessionFit(s.info, s.samples, "s.json", SessionFitRequest{});
    EXPECT_FALSE(o.fit.determined);
    EXPECT_FALSE(o.fit.undetermined.empty());
    EXPECT_FALSE(o.uncertainty); // no U and no figures for a fit that does not determine them
    EXPECT_FALSE(o.figures);
    ASSERT_FALSE(o.next.empty());
    for (std::size_t i = 1; i < o.next.size(); ++i)
        EXPECT_GE(o.next[i - 1].gain, o.next[i].gain) << "ranked best first";
    EXPECT_GT(o.next.front().gain, 0.0);
    const std::vector<RankedPlacement> again = rankNextForSession(o.fit, s.info, s.samples);
    ASSERT_EQ(o.next.size(), again.size());
    for (std::size_t i = 0; i < again.size(); ++i)
        EXPECT_EQ(o.next[i].trial.id, again[i].trial.id);
}

TEST(SessionFit, ABadRequestAndATrialCountedTwiceAreRefusedInWords)
{
    auto s = sim::simulateSession(recommendedPlan(), sim::noiseFreeOptions(), 33);
    SessionFitRequest r;
    r.fit.caliperSigmaMm = 0.0;
    EXPECT_NE(refusalOf(s, r).find("caliper resolution"), std::string::npos) << refusalOf(s, r);

    // The first trial's window again under another id: refused unless allowed, then warned.
    Trial copy = s.info.trials.front();
    copy.id += "-again";
    s.info.trials.push_back(copy);
    const std::string why = refusalOf(s, SessionFitRequest{});
    EXPECT_NE(why.find(s.info.trials.front().id), std::string::npos) << why;
    EXPECT_NE(why.find(copy.id), std::string::npos) << why;
    SessionFitRequest allow;
    allow.allowOverlap = true;
    const SessionFitOutcome o = runSessionFit(s.info, s.samples, "s.json", allow);
    ASSERT_EQ(o.warnings.size(), 1u);
    EXPECT_NE(o.warnings.front().find(copy.id), std::string::npos) << o.warnings.front();
}

} // namespace tst_session_fit
