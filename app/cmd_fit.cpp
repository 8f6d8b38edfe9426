// accelcal fit: slide + static calibration of a session (DESIGN §2).
#include "app/cli.h"
#include "core/calib/estimator.h"
#include "core/calib/planner.h"
#include "core/formats/coefficients_json.h"
#include "core/formats/fit_coefficients.h"
#include "core/formats/json_util.h"
#include "core/formats/session_json.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>

using namespace accelcal;

namespace {

const char *const kAxis[3] = {"x", "y", "z"};

QString matrixText(const char *name, const Mat3 &m, const Mat3 &s)
{
    QString text = QStringLiteral("  %1 =\n").arg(QLatin1String(name));
    for (int r = 0; r < 3; ++r) {
        text += QStringLiteral("    ");
        for (int c = 0; c < 3; ++c)
            text += QStringLiteral("%1 ± %2   ").arg(m(r, c), 14, 'g', 8).arg(s(r, c), -9, 'g', 2);
        text += QLatin1Char('\n');
    }
    return text;
}

QJsonArray vec(const Vec3 &v)
{
    return json::toJson(v);
}

QJsonObject resultJson(const FitResult &f)
{
    QJsonArray trials;
    for (const TrialFit &t : f.trials) {
        QJsonObject o{{QStringLiteral("id"), QString::fromStdString(t.id)},
                      {QStringLiteral("kind"), t.kind == TrialKind::Slide
                                                   ? QStringLiteral("slide")
                                                   : QStringLiteral("static")},
                      {QStringLiteral("used"), t.used}};
        if (!t.used) {
            o[QStringLiteral("rejected")] = QString::fromStdString(t.rejectReason);
        } else {
            o[QStringLiteral("static_residual_mps2")] = vec(t.staticResidual);
            if (t.kind == TrialKind::Slide) {
                o[QStringLiteral("displacement_residual_mm")] = vec(t.displacementResidualMm);
                o[QStringLiteral("velocity_residual_mmps")] = vec(t.velocityResidualMmps);
            }
            o[QStringLiteral("normalised_residual")] = t.normalisedResidual;
            o[QStringLiteral("flagged")] = t.flagged;
            o[QStringLiteral("weight")] = t.weight;
        }
        trials.append(o);
    }
    QJsonArray und;
    for (const Undetermined &u : f.undetermined)
        und.append(QJsonObject{{QStringLiteral("what"), QString::fromStdString(u.what)},
                               {QStringLiteral("why"), QString::fromStdString(u.why)},
                               {QStringLiteral("advice"), QString::fromStdString(u.advice)}});
    QJsonArray notes;
    for (const std::string &n : f.notes)
        notes.append(QString::fromStdString(n));
    QJsonObject o{{QStringLiteral("determined"), f.determined},
                  {QStringLiteral("trials"), trials},
                  {QStringLiteral("undetermined"), und},
                  {QStringLiteral("notes"), notes}};
    if (!f.determined)
        o[QStringLiteral("refusal")] = QString::fromStdString(f.refusal);
    return o;
}

QString summary(const FitResult &f)
{
    QString t;
    int rejected = 0;
    for (const TrialFit &tr : f.trials)
        if (!tr.used) {
            ++rejected;
            t += QStringLiteral("rejected trial %1: %2\n")
                     .arg(QString::fromStdString(tr.id), QString::fromStdString(tr.rejectReason));
        }
    if (!f.determined) {
        t += QStringLiteral("NOT DETERMINED: %1\n").arg(QString::fromStdString(f.refusal));
    } else {
        t += QStringLiteral("model: %1, %2 trials used%3, condition %4\n")
                 .arg(QString::fromStdString(describe(f.variant)))
                 .arg(f.usedTrials)
                 .arg(rejected ? QStringLiteral(" (%1 rejected)").arg(rejected) : QString())
                 .arg(f.condition, 0, 'g', 3);
        const SensorModel s{f.model.kind, f.sigma};
        t += QStringLiteral("coefficients (raw units → m/s², fixture frame), ± 1σ:\n");
        t += matrixText("T", f.model.T(), s.T());
        if (f.model.kind == ModelKind::Quadratic) {
            t += matrixText("A", f.model.A(), s.A());
            t += matrixText("S", f.model.S(), s.S());
        }
        t += QStringLiteral("  b = ");
        for (int i = 0; i < 3; ++i)
            t += QStringLiteral("%1 ± %2   ")
                     .arg(f.model.b()[i], 0, 'g', 8)
                     .arg(f.sigma(i, 9), 0, 'g', 2);
        t += QStringLiteral("\nresiduals: static rms %1 m/s², displacement rms %2 mm, χ²/dof %3 "
                            "(%4 dof), fixture precision %5° (%6), static model error %7 m/s²\n")
                 .arg(f.rmsStaticMps2, 0, 'g', 3)
                 .arg(f.rmsDisplacementMm, 0, 'g', 3)
                 .arg(f.dof > 0 ? f.chi2 / f.dof : 0.0, 0, 'f', 2)
                 .arg(f.dof)
                 .arg(f.fixturePrecisionDeg, 0, 'g', 2)
                 .arg(f.fixturePrecisionEstimated ? QStringLiteral("estimated")
                                                  : QStringLiteral("given"))
                 .arg(f.staticModelErrorMps2, 0, 'g', 2);
        t += QStringLiteral(
            "per trial (static |r| m/s², displacement along rail mm, normalised):\n");
        for (const TrialFit &tr : f.trials) {
            if (!tr.used)
                continue;
            t +=
                QStringLiteral("  %1 %2 %3 %4%5\n")
                    .arg(QString::fromStdString(tr.id), -6)
                    .arg(tr.staticResidual.norm(), 10, 'f', 5)
                    .arg(tr.kind == TrialKind::Slide
                             ? QString::number(tr.displacementResidualMm.x(), 'f', 3)
                             : QStringLiteral("-"),
                         9)
                    .arg(tr.normalisedResidual, 7, 'f', 2)
                    .arg(tr.flagged
                             ? QStringLiteral(
                                   "  FLAGGED: residual over 3σ, redo or check the caliper reading")
                             : QString());
        }
    }
    for (const Undetermined &u : f.undetermined)
        t += QStringLiteral("undetermined: %1 — %2; %3\n")
                 .arg(QString::fromStdString(u.what), QString::fromStdString(u.why),
                      QString::fromStdString(u.advice));
    for (const std::string &n : f.notes)
        t += QStringLiteral("note: %1\n").arg(QString::fromStdString(n));
    return t;
}

QString nextPlacements(const FitResult &f, const LoadedSession &s)
{
    if (f.undetermined.empty())
        return {};
    const double rate = s.samples.size() > 1 ? static_cast<double>(s.samples.size() - 1) /
                                                   (s.samples.t.back() - s.samples.t.front())
                                             : 100.0;
    const auto ranked = rankNextPlacements(f, candidatePlacements(), s.info.gravity, rate);
    QString t = QStringLiteral("next best placements:\n");
    for (std::size_t i = 0; i < 3 && i < ranked.size(); ++i)
        t += QStringLiteral("  %1. %2\n")
                 .arg(i + 1)
                 .arg(QString::fromStdString(ranked[i].trial.instruction));
    return t;
}

int run(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Fit the calibration model to a session's trials."));
    p.addPositionalArgument(QStringLiteral("SESSION"), QStringLiteral("Session manifest (JSON)."));
    p.addOptions({
        {{QStringLiteral("o"), QStringLiteral("output")},
         QStringLiteral("Write the coefficients JSON here."),
         QStringLiteral("FILE")},
        {QStringLiteral("model"),
         QStringLiteral("auto (default: the richest determined model), linear or quadratic."),
         QStringLiteral("MODEL")},
        {QStringLiteral("robust"), QStringLiteral("Down-weight trials with large residuals.")},
        {QStringLiteral("json"), QStringLiteral("Print the result as JSON instead of a summary.")},
        {QStringLiteral("caliper-resolution"), QStringLiteral("Caliper 1σ in mm (default 0.02)."),
         QStringLiteral("MM")},
        {QStringLiteral("fixture-precision"),
         QStringLiteral("Placement precision in degrees (default: estimated from the data)."),
         QStringLiteral("DEG")},
    });
    int code = 0;
    if (!cli::parseArgs(p, QStringLiteral("fit"), args, code))
        return code;
    const QString verb = QStringLiteral("fit");
    if (p.positionalArguments().size() != 1)
        return cli::fail(verb,
                         QStringLiteral("expected one SESSION.json (see accelcal fit --help)"),
                         cli::BadInput);
    FitOptions opt;
    const QString model = p.value(QStringLiteral("model"));
    if (model.isEmpty() || model == QLatin1String("auto"))
        opt.model = ModelChoice::Auto;
    else if (model == QLatin1String("linear"))
        opt.model = ModelChoice::Linear;
    else if (model == QLatin1String("quadratic"))
        opt.model = ModelChoice::Quadratic;
    else
        return cli::fail(
            verb,
            QStringLiteral("unknown --model '%1' (expected auto, linear or quadratic)").arg(model),
            cli::BadInput);
    opt.robust = p.isSet(QStringLiteral("robust"));
    bool ok = true;
    if (p.isSet(QStringLiteral("caliper-resolution"))) {
        opt.caliperSigmaMm = p.value(QStringLiteral("caliper-resolution")).toDouble(&ok);
        if (!ok || !(opt.caliperSigmaMm > 0.0 && opt.caliperSigmaMm < 10.0))
            return cli::fail(
                verb,
                QStringLiteral("--caliper-resolution must be a number of mm between 0 and 10"),
                cli::BadInput);
    }
    if (p.isSet(QStringLiteral("fixture-precision"))) {
        opt.fixturePrecisionDeg = p.value(QStringLiteral("fixture-precision")).toDouble(&ok);
        if (!ok || !(opt.fixturePrecisionDeg >= 0.0 && opt.fixturePrecisionDeg < 10.0))
            return cli::fail(
                verb,
                QStringLiteral("--fixture-precision must be a number of degrees from 0 to 10"),
                cli::BadInput);
    }
    LoadedSession s;
    try {
        s = loadSession(p.positionalArguments().front());
    } catch (const InputError &e) {
        return cli::fail(verb, QString::fromStdString(e.what()), cli::BadInput);
    }
    for (const std::string &n : s.notes)
        cli::err(QStringLiteral("note: %1\n").arg(QString::fromStdString(n)));
    const FitResult f = fitSession(s.info, s.samples, opt);
    // Export before printing, so that a closed stdout (`| head`) cannot lose the file.
    if (f.determined && p.isSet(QStringLiteral("output"))) {
        const CoefficientsFile c = coefficientsFromFit(f, s.info);
        QString error;
        if (!writeCoefficientsFile(p.value(QStringLiteral("output")), c, error))
            return cli::fail(verb, error, cli::Failure);
    }
    if (p.isSet(QStringLiteral("json"))) {
        QJsonObject o = resultJson(f);
        if (f.determined)
            o[QStringLiteral("coefficients")] = toJson(coefficientsFromFit(f, s.info));
        cli::out(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)));
    } else {
        cli::out(summary(f) + nextPlacements(f, s));
    }
    if (!f.determined)
        return f.usedTrials < 2 ? cli::BadInput : cli::NotDetermined;
    return cli::Ok;
}

} // namespace

ACCELCAL_VERB(fit, "fit", "fit the calibration model to a session (slides + static poses)", run);
