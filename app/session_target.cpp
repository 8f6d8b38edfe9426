#include "app/session_target.h"

#include "app/cli.h"
#include "core/calib/estimator.h"

#include <QJsonArray>

#include <cmath>

namespace accelcal::cli {

QCommandLineOption targetUOption()
{
    return {QStringLiteral("target-u"),
            QStringLiteral("The accuracy the session should reach: expanded uncertainty U(k=2) at "
                           "1 g in the worst orientation, in milli-g (default: the part's, a "
                           "tenth of its zero-g tolerance: 5 for an MPU-6050). Says whether it "
                           "is reached, which trial to add next, or that this fixture cannot "
                           "reach it."),
            QStringLiteral("MG")};
}

bool readTarget(const QCommandLineParser &p, SessionTarget &target, QString &error)
{
    return realOption(p, QStringLiteral("target-u"), fit_ranges::targetUMg, target.targetUMg,
                      error);
}

namespace {

QString targetText(const SessionProgress &p, const SessionInfo &info, bool given)
{
    QString t = QStringLiteral("target: U(k=2) ≤ %1 mg at 1 g in the worst orientation")
                    .arg(p.targetUMg, 0, 'g', 3);
    const double tol = zeroGToleranceMg(info.part);
    if (tol > 0.0)
        t += QStringLiteral(" (%1%2 % of the %3's ±%4 mg zero-g tolerance)")
                 .arg(given ? QString() : QStringLiteral("the part's default: "))
                 .arg(100.0 * p.targetUMg / tol, 0, 'g', 2)
                 .arg(QString::fromStdString(info.part))
                 .arg(tol, 0, 'g', 3);
    else if (!given)
        t += QStringLiteral(" (the default for a part AccelCal does not know)");
    return t;
}

} // namespace

QString progressText(const SessionProgress &p, const SessionInfo &info, bool targetGiven, int top)
{
    QString t = targetText(p, info, targetGiven) + QLatin1Char('\n') +
                QString::fromStdString(p.summary) + QLatin1Char('\n');
    if (p.state != SessionState::Continue && p.state != SessionState::Undetermined)
        return t;
    const double mg = 1e-3 * info.gravity;
    t += p.state == SessionState::Continue
             ? QStringLiteral("next best trials (U expected after each):\n")
             : QStringLiteral("next best trials (information gain):\n");
    for (int i = 0; i < top && i < static_cast<int>(p.ranked.size()); ++i) {
        const PredictedPlacement &r = p.ranked[static_cast<std::size_t>(i)];
        const QString kind = r.trial.kind == TrialKind::Slide ? QStringLiteral("slide")
                                                              : QStringLiteral("static hold");
        t += std::isfinite(r.uMps2)
                 ? QStringLiteral("  %1. %2, %3  (U %4 mg)\n")
                       .arg(i + 1)
                       .arg(kind, QString::fromStdString(r.trial.instruction.english()))
                       .arg(r.uMps2 / mg, 0, 'g', 3)
                 : QStringLiteral("  %1. %2, %3  (gain %4)\n")
                       .arg(i + 1)
                       .arg(kind, QString::fromStdString(r.trial.instruction.english()))
                       .arg(r.gain, 0, 'f', 2);
    }
    return t;
}

QJsonObject progressJson(const SessionProgress &p, const SessionInfo &info, bool targetGiven,
                         int top)
{
    const double mg = 1e-3 * info.gravity;
    QJsonObject o{{QStringLiteral("state"), QString::fromStdString(stateKey(p.state))},
                  {QStringLiteral("target_u_mg"), p.targetUMg},
                  {QStringLiteral("target_given"), targetGiven},
                  {QStringLiteral("trials"), p.trials},
                  {QStringLiteral("recorded_s"), p.recordedS},
                  {QStringLiteral("model_floor_mg"), p.modelFloorMg},
                  {QStringLiteral("fixture_precision_deg"), p.fixturePrecisionDeg},
                  {QStringLiteral("summary"), QString::fromStdString(p.summary)}};
    if (std::isfinite(p.uMg))
        o[QStringLiteral("u_mg")] = p.uMg;
    if (std::isfinite(p.floorMg))
        o[QStringLiteral("floor_mg")] = p.floorMg;
    if (!p.advice.empty())
        o[QStringLiteral("advice")] = QString::fromStdString(p.advice);
    QJsonArray next;
    for (int i = 0; i < top && i < static_cast<int>(p.ranked.size()); ++i) {
        const PredictedPlacement &r = p.ranked[static_cast<std::size_t>(i)];
        QJsonObject n{
            {QStringLiteral("kind"),
             r.trial.kind == TrialKind::Slide ? QStringLiteral("slide") : QStringLiteral("static")},
            {QStringLiteral("instruction"), QString::fromStdString(r.trial.instruction.english())},
            {QStringLiteral("gain"), r.gain}};
        if (std::isfinite(r.uMps2))
            n[QStringLiteral("expected_u_mg")] = r.uMps2 / mg;
        next.append(n);
    }
    o[QStringLiteral("next")] = next;
    return o;
}

} // namespace accelcal::cli
