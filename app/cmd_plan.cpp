// accelcal plan: the recommended trial plan, or, for a session so far, the next best placements.
#include "adapters/formats/session_json.h"
#include "app/cli.h"
#include "app/session_target.h"
#include "core/usecase/session_fit.h"

#include <QJsonDocument>

using namespace accelcal;

namespace {

QString placementText(const Placement &p)
{
    if (!p.up.empty())
        return QStringLiteral("up %1, along %2")
            .arg(QString::fromStdString(p.up), QString::fromStdString(p.along));
    QString t = QStringLiteral("R_fixture_to_rail [");
    for (int r = 0; r < 3; ++r)
        t += QStringLiteral("[%1 %2 %3]")
                 .arg(p.R(r, 0), 0, 'f', 4)
                 .arg(p.R(r, 1), 0, 'f', 4)
                 .arg(p.R(r, 2), 0, 'f', 4);
    return t + QLatin1Char(']');
}

int run(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Print a trial plan, or with --session say where the session stands against its target "
        "accuracy and which trials would help most next."));
    p.addOptions({
        {QStringLiteral("plan"),
         QStringLiteral("recommended (default), faces, one-rail or dynamic."),
         QStringLiteral("NAME")},
        {QStringLiteral("session"),
         QStringLiteral("The session so far: is its target reached, and which trial next?"),
         QStringLiteral("FILE")},
        {QStringLiteral("top"), QStringLiteral("How many ranked placements to print (default 5)."),
         QStringLiteral("N")},
        {QStringLiteral("json"), QStringLiteral("With --session: print where the session stands "
                                                "as JSON.")},
        cli::targetUOption(),
        cli::allowOverlapOption(),
    });
    int code = 0;
    const QString verb = QStringLiteral("plan");
    if (!cli::parseArgs(p, verb, args, code))
        return code;
    SessionTarget target;
    QString error;
    if (!cli::readTarget(p, target, error))
        return cli::fail(verb, error, cli::BadInput);
    if (p.isSet(QStringLiteral("session"))) {
        LoadedSession s;
        SessionFitOutcome o;
        try {
            const QString manifest = p.value(QStringLiteral("session"));
            s = loadSession(manifest);
            SessionFitRequest request;
            request.allowOverlap = p.isSet(QStringLiteral("allow-overlap"));
            o = runSessionFit(s.info, s.samples, manifest.toStdString(), request);
            cli::warnAll(o.warnings);
        } catch (const InputError &e) {
            return cli::fail(verb, QString::fromStdString(e.what()), cli::BadInput);
        }
        long long topN = 5;
        if (!cli::intOption(p, QStringLiteral("top"), 1, 1000, topN, error))
            return cli::fail(verb, error, cli::BadInput);
        const int top = static_cast<int>(topN);
        const SessionProgress progress = assessSession(o, s.info, s.samples, target);
        const bool given = p.isSet(QStringLiteral("target-u"));
        if (p.isSet(QStringLiteral("json"))) {
            cli::out(QString::fromUtf8(
                QJsonDocument(cli::progressJson(progress, s.info, given, top)).toJson()));
            return cli::Ok;
        }
        cli::out(QStringLiteral("%1 trials so far; model %2.\n")
                     .arg(s.info.trials.size())
                     .arg(o.fit.determined ? QString::fromStdString(describe(o.fit.variant))
                                           : QStringLiteral("not determined")));
        cli::out(cli::progressText(progress, s.info, given, top));
        return cli::Ok;
    }
    const QString name = p.value(QStringLiteral("plan")).isEmpty()
                             ? QStringLiteral("recommended")
                             : p.value(QStringLiteral("plan"));
    std::vector<PlannedTrial> plan;
    if (!planByName(name.toStdString(), plan))
        return cli::fail(verb, QStringLiteral("unknown plan '%1'").arg(name), cli::BadInput);
    cli::out(
        QStringLiteral(
            "Plan '%1': %2 trials on %2 mounts (remount the sensor before each: the placement "
            "error averages down only with the number of mounts). Each slide: hold still ≥ 1 s, "
            "slide the carriage to the stop, hold still ≥ 1 s, type the caliper reading.\n")
            .arg(name)
            .arg(plan.size()));
    for (const PlannedTrial &t : plan)
        cli::out(QStringLiteral("  %1 %2 %3 %4\n")
                     .arg(QString::fromStdString(t.id), -4)
                     .arg(t.kind == TrialKind::Slide
                              ? QStringLiteral("slide %1 mm").arg(t.distanceMm, 0, 'f', 0)
                              : QStringLiteral("static"),
                          -13)
                     .arg(QString::fromStdString(t.instruction.english()))
                     .arg(placementText(t.placement)));
    return cli::Ok;
}

} // namespace

ACCELCAL_VERB(plan, "plan", "print the recommended trial plan, or rank the next placement", run);
