// accelcal fit: slide + static calibration of a session (docs/physics.md §2); with --joint, the
// joint mode for uncertain fixtures (core/calib/joint.h): the same session, the same summary, JSON
// and exit codes, so it is a mode of this verb rather than a verb of its own.
#include "adapters/formats/coefficients_json.h"
#include "adapters/formats/fit_coefficients.h"
#include "adapters/formats/json_util.h"
#include "adapters/formats/noise_json.h"
#include "adapters/formats/session_json.h"
#include "adapters/usecase/calibration_history.h"
#include "app/cli.h"
#include "app/session_target.h"
#include "core/calib/estimator.h"
#include "core/calib/expanded_uncertainty.h"
#include "core/calib/joint.h"
#include "core/calib/static_intervals.h"
#include "core/io/samples_csv.h"
#include "core/usecase/session_fit.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>
#include <optional>

using namespace accelcal;

namespace {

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

QJsonObject resultJson(const SessionFitOutcome &outcome, const LoadedSession &s)
{
    const FitResult &f = outcome.fit;
    const std::optional<ExpandedUncertainty> &unc = outcome.uncertainty;
    const std::optional<TemperatureSpan> &rests = outcome.temperature;
    const SampleSeries *times = &s.samples;
    QJsonArray trials;
    for (const TrialFit &t : f.trials) {
        QJsonObject o{{QStringLiteral("id"), QString::fromStdString(t.id)},
                      {QStringLiteral("kind"), t.kind == TrialKind::Slide
                                                   ? QStringLiteral("slide")
                                                   : QStringLiteral("static")},
                      {QStringLiteral("used"), t.used}};
        if (!t.used) {
            o[QStringLiteral("rejected")] = QString::fromStdString(t.rejectReason.english());
        } else {
            const Segmentation &g = t.segmentation;
            auto span = [&](const Span &sp) {
                return sp.size() == 0 ? QJsonArray{}
                                      : QJsonArray{times->t[sp.begin], times->t[sp.end - 1]};
            };
            o[QStringLiteral("rest_before_s")] = span(g.restBefore);
            if (t.kind == TrialKind::Slide) {
                o[QStringLiteral("motion_detected_s")] = span(g.detected);
                o[QStringLiteral("integration_s")] = span(g.motion);
                o[QStringLiteral("rest_after_s")] = span(g.restAfter);
                o[QStringLiteral("integrated_distance_mm")] = t.integratedMm;
            }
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
        und.append(
            QJsonObject{{QStringLiteral("what"), QString::fromStdString(u.what.english())},
                        {QStringLiteral("why"), QString::fromStdString(u.why.english())},
                        {QStringLiteral("advice"), QString::fromStdString(u.advice.english())},
                        {QStringLiteral("code"), QLatin1String(diagnosisInfo(u.what.code).name)}});
    QJsonArray notes;
    for (const Diagnosis &n : f.notes)
        notes.append(QString::fromStdString(n.english()));
    QJsonObject o{{QStringLiteral("determined"), f.determined},
                  {QStringLiteral("trials"), trials},
                  {QStringLiteral("undetermined"), und},
                  {QStringLiteral("notes"), notes}};
    if (!f.determined) {
        o[QStringLiteral("refusal")] = QString::fromStdString(f.refusal.english());
        o[QStringLiteral("refusal_code")] = QLatin1String(diagnosisInfo(f.refusal.code).name);
    }
    o[QStringLiteral("converged")] = f.converged;
    o[QStringLiteral("exportable")] = f.exportable();
    // The words as before; the codes (docs/formats.md, "Diagnoses") for scripts that want them.
    QJsonArray inc, codes;
    for (const Diagnosis &i : f.inconsistencies) {
        inc.append(QString::fromStdString(i.english()));
        codes.append(QLatin1String(diagnosisInfo(i.code).name));
    }
    o[QStringLiteral("inconsistencies")] = inc;
    o[QStringLiteral("inconsistency_codes")] = codes;
    if (!f.advice.empty())
        o[QStringLiteral("advice")] = QString::fromStdString(f.adviceText());
    QJsonArray redo;
    for (const std::string &i : f.redo)
        redo.append(QString::fromStdString(i));
    o[QStringLiteral("redo")] = redo;
    o[QStringLiteral("mounts")] = f.mounts;
    if (f.fixturePrecisionEstimated)
        o[QStringLiteral("fixture_precision_dof")] = f.fixturePrecisionDof;
    if (!f.tableOneComparison.empty())
        o[QStringLiteral("table_1_comparison")] = QString::fromStdString(f.tableOneComparison);
    if (f.precisionShortfall)
        o[QStringLiteral("precision_shortfall")] =
            QString::fromStdString(f.precisionShortfall->english());
    o[QStringLiteral("temperature")] = temperatureJson(rests);
    if (outcome.figures)
        o[QStringLiteral("datasheet_figures")] = datasheetFiguresJson(*outcome.figures);
    if (unc) {
        // Empty, with the reason, when no expanded uncertainty can be stated.
        o[QStringLiteral("expanded_uncertainty")] = expandedUncertaintyJson(*unc);
        if (!unc->valid)
            o[QStringLiteral("expanded_uncertainty_refusal")] =
                QString::fromStdString(unc->refusal.english());
    }
    return o;
}

QString summary(const SessionFitOutcome &outcome, const LoadedSession &session)
{
    const FitResult &f = outcome.fit;
    const std::optional<ExpandedUncertainty> &unc = outcome.uncertainty;
    const std::optional<TemperatureSpan> &span = outcome.temperature;
    const SampleSeries &samples = session.samples;
    QString t;
    int rejected = 0;
    for (const TrialFit &tr : f.trials)
        if (!tr.used) {
            ++rejected;
            t += QStringLiteral("rejected trial %1: %2\n")
                     .arg(QString::fromStdString(tr.id),
                          QString::fromStdString(tr.rejectReason.english()));
        }
    if (!f.determined) {
        t +=
            QStringLiteral("NOT DETERMINED: %1\n").arg(QString::fromStdString(f.refusal.english()));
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
        if (outcome.figures)
            t += QLatin1Char('\n') +
                 QString::fromStdString(formatDatasheetFigures(*outcome.figures));
        t += QStringLiteral("residuals: static rms %1 m/s², displacement rms %2 mm, χ²/dof %3 "
                            "(%4 dof), fixture precision %5° (%6), static model error %7 m/s²\n")
                 .arg(f.rmsStaticMps2, 0, 'g', 3)
                 .arg(f.rmsDisplacementMm, 0, 'g', 3)
                 .arg(f.dof > 0 ? f.chi2 / f.dof : 0.0, 0, 'f', 2)
                 .arg(f.dof)
                 .arg(f.fixturePrecisionDeg, 0, 'g', 2)
                 .arg(f.fixturePrecisionEstimated ? QStringLiteral("estimated")
                                                  : QStringLiteral("given"))
                 .arg(f.staticModelErrorMps2, 0, 'g', 2);
        // The expanded uncertainty, then the temperatures it holds over (the rests').
        const QString temperature = QString::fromStdString(temperatureSpanText(span));
        if (unc)
            for (const std::string &line : describeExpandedUncertainty(*unc))
                t += QString::fromStdString(line) + QLatin1Char('\n');
        if (unc && unc->valid)
            t += (span ? QStringLiteral("U(k=%1) holds over %2\n")
                       : QStringLiteral("U(k=%1) holds at the temperature of the calibration, "
                                        "which is not known: %2\n"))
                     .arg(unc->coverageFactor)
                     .arg(temperature);
        else
            t += temperature + QLatin1Char('\n');
        t += QStringLiteral(
            "per trial (static |r| m/s², displacement along rail mm, normalised; rests and "
            "integration window in s, integrated distance mm, rest temperature °C):\n");
        for (const TrialFit &tr : f.trials) {
            if (!tr.used)
                continue;
            const Segmentation &g = tr.segmentation;
            auto range = [&](const Span &sp) {
                return sp.size() == 0 ? QStringLiteral("-")
                                      : QStringLiteral("%1–%2")
                                            .arg(samples.t[sp.begin], 0, 'f', 2)
                                            .arg(samples.t[sp.end - 1], 0, 'f', 2);
            };
            const QString windows =
                tr.kind == TrialKind::Slide
                    ? QStringLiteral("  rest %1, motion %2 (detected %3), rest %4, %5 mm")
                          .arg(range(g.restBefore), range(g.motion), range(g.detected),
                               range(g.restAfter))
                          .arg(tr.integratedMm, 0, 'f', 1)
                    : QStringLiteral("  rest %1").arg(range(g.restBefore));
            const double c = trialTemperature(tr, samples);
            const QString temp =
                std::isfinite(c) ? QStringLiteral(", %1 °C").arg(c, 0, 'f', 1) : QString();
            t +=
                QStringLiteral("  %1 %2 %3 %4%5%6\n")
                    .arg(QString::fromStdString(tr.id), -6)
                    .arg(tr.staticResidual.norm(), 10, 'f', 5)
                    .arg(tr.kind == TrialKind::Slide
                             ? QString::number(tr.displacementResidualMm.x(), 'f', 3)
                             : QStringLiteral("-"),
                         9)
                    .arg(tr.normalisedResidual, 7, 'f', 2)
                    .arg(windows + temp)
                    .arg(tr.flagged
                             ? QStringLiteral(
                                   "  FLAGGED: residual over 3σ, redo or check the caliper reading")
                             : QString());
        }
    }
    for (const Undetermined &u : f.undetermined)
        t += QStringLiteral("undetermined: %1 — %2; %3\n")
                 .arg(QString::fromStdString(u.what.english()),
                      QString::fromStdString(u.why.english()),
                      QString::fromStdString(u.advice.english()));
    for (const Diagnosis &n : f.notes)
        t += QStringLiteral("note: %1\n").arg(QString::fromStdString(n.english()));
    if (!f.tableOneComparison.empty())
        t += QStringLiteral("accuracy: %1\n").arg(QString::fromStdString(f.tableOneComparison));
    for (const Diagnosis &n : f.inconsistencies)
        t += QStringLiteral("INCONSISTENT: %1\n").arg(QString::fromStdString(n.english()));
    if (!f.advice.empty())
        t += QStringLiteral("what to do: %1\n").arg(QString::fromStdString(f.adviceText()));
    if (f.precisionShortfall)
        t += QStringLiteral("IMPRECISE: %1\n")
                 .arg(QString::fromStdString(f.precisionShortfall->english()));
    return t;
}

QString nextPlacements(const std::vector<RankedPlacement> &ranked)
{
    if (ranked.empty())
        return {};
    QString t = QStringLiteral("next best placements:\n");
    for (std::size_t i = 0; i < 3 && i < ranked.size(); ++i)
        t += QStringLiteral("  %1. %2\n")
                 .arg(i + 1)
                 .arg(QString::fromStdString(ranked[i].trial.instruction.english()));
    return t;
}

const QString kVerb = QStringLiteral("fit");

void addOptions(QCommandLineParser &p)
{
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
         QStringLiteral("Placement precision in degrees (default: estimated from the data; with "
                        "--joint the stated prior, default 0.1)."),
         QStringLiteral("DEG")},
        {QStringLiteral("joint"),
         QStringLiteral("Joint mode: gravity-norm rows at every rest, slide magnitudes, and "
                        "orientation rows with the fixture prior; prints the prior sensitivity.")},
        {QStringLiteral("poses"),
         QStringLiteral("With --joint: extra orientation-free static poses, the static intervals "
                        "of this recording (same sensor, raw units)."),
         QStringLiteral("SAMPLES.csv")},
        {QStringLiteral("poses-init-static"),
         QStringLiteral("Initial rest of the --poses recording in s (default 50)."),
         QStringLiteral("S")},
        {QStringLiteral("noise"),
         QStringLiteral("Noise model from accelcal noise --json (raw units): rest-mean and "
                        "integral σ from it instead of each rest's sample variance."),
         QStringLiteral("NOISE.json")},
        {QStringLiteral("force"),
         QStringLiteral("Export even a fit that disagrees with its own data, did not converge "
                        "or is far from the nominal scale (experts only): the file then says "
                        "NOT A VALID CALIBRATION on its first line.")},
        {QStringLiteral("require-u"),
         QStringLiteral("A precision target: refuse (exit 3) a fit whose expanded uncertainty "
                        "U(k=2) at 1 g is above MG milli-g on any axis in its worst orientation, "
                        "saying what would reach it (default: none; a consistent fit is "
                        "exported with its U)."),
         QStringLiteral("MG")},
        cli::targetUOption(),
        cli::allowOverlapOption(),
        {QStringLiteral("no-history"),
         QStringLiteral("Do not keep the exported file in the sensor's calibration history "
                        "(accelcal history).")},
        {QStringLiteral("store"),
         QStringLiteral("The calibration history's folder (default: $ACCELCAL_STORE, else "
                        "accelcal/calibrations in the user's data folder)."),
         QStringLiteral("DIR")},
    });
}

struct Request
{
    FitOptions opt;
    bool joint = false;
    bool priorGiven = false;
    double priorDeg = 0.1;
    QString poses;
    double posesInitStatic = 50.0;
    SessionTarget target;
    bool targetGiven = false;
};

bool readRequest(const QCommandLineParser &p, Request &r, QString &error)
{
    const QString model = p.value(QStringLiteral("model"));
    if (!model.isEmpty() && !parseModelChoice(model.toStdString(), r.opt.model)) {
        error =
            QStringLiteral("unknown --model '%1' (expected auto, linear or quadratic)").arg(model);
        return false;
    }
    r.opt.robust = p.isSet(QStringLiteral("robust"));
    r.joint = p.isSet(QStringLiteral("joint"));
    if (!cli::realOption(p, QStringLiteral("caliper-resolution"), fit_ranges::caliperMm,
                         r.opt.caliperSigmaMm, error))
        return false;
    if (!cli::realOption(p, QStringLiteral("require-u"), fit_ranges::requireUMg, r.opt.requireUMg,
                         error))
        return false;
    r.targetGiven = p.isSet(QStringLiteral("target-u"));
    if (!cli::readTarget(p, r.target, error))
        return false;
    if (r.joint) {
        r.priorGiven = p.isSet(QStringLiteral("fixture-precision"));
        // The stated prior (degrees): above 0, as a perfect fixture would make the
        // orientation rows exact.
        if (!cli::realOption(p, QStringLiteral("fixture-precision"), fit_ranges::jointPriorDeg,
                             r.priorDeg, error))
            return false;
    } else if (!cli::realOption(p, QStringLiteral("fixture-precision"),
                                fit_ranges::fixturePrecisionDeg, r.opt.fixturePrecisionDeg,
                                error)) {
        return false;
    }
    for (const char *name : {"poses", "poses-init-static"})
        if (!r.joint && p.isSet(QLatin1String(name))) {
            error = QStringLiteral("--%1 needs --joint").arg(QLatin1String(name));
            return false;
        }
    r.poses = p.value(QStringLiteral("poses"));
    return cli::realOption(p, QStringLiteral("poses-init-static"), {0.0, 1e6, true, false},
                           r.posesInitStatic, error);
}

std::vector<RestPose> readPoses(const Request &r)
{
    if (r.poses.isEmpty())
        return {};
    const CsvReadResult csv = readSamplesCsv(r.poses.toStdString());
    for (const Diagnosis &n : csv.notes)
        cli::err(
            QStringLiteral("note: %1: %2\n").arg(r.poses, QString::fromStdString(n.english())));
    StaticDetectionSettings ds;
    ds.initStaticSeconds = r.posesInitStatic;
    const StaticDetection det = detectStaticIntervals(csv.samples, ds);
    cli::err(
        QStringLiteral("note: %1: %2 static poses found\n").arg(r.poses).arg(det.intervals.size()));
    return posesFromIntervals(det.intervals, det.samplePeriod);
}

int finish(const QCommandLineParser &p, const SessionFitOutcome &o, const QString &text,
           const QJsonObject &extra, const LoadedSession &s)
{
    const FitResult &f = o.fit;
    const bool force = p.isSet(QStringLiteral("force"));
    const bool exportable = f.exportable();
    const QString why = QString::fromStdString(f.whyNotExportable());
    const std::optional<CoefficientsFile> coefficients = coefficientsOf(o, s.info);
    // Export before printing, so that a closed stdout (`| head`) cannot lose the file; never a
    // calibration that disagrees with its own data (unless forced, and then marked).
    if (coefficients && p.isSet(QStringLiteral("output")) && (exportable || force)) {
        QString error;
        if (!writeCoefficientsFile(p.value(QStringLiteral("output")), *coefficients, error))
            return cli::fail(kVerb, error, cli::Failure);
        // Kept in the sensor's calibration history too; the user's file is written whatever
        // happens there.
        if (!p.isSet(QStringLiteral("no-history"))) {
            const HistoryAddition h = addToCalibrationHistory(
                *coefficients, p.value(QStringLiteral("output")), p.value(QStringLiteral("store")));
            for (const std::string &n : h.notes)
                cli::err(QStringLiteral("note: %1\n").arg(QString::fromStdString(n)));
            cli::err(h.ok ? QStringLiteral("note: %1\n").arg(h.note())
                          : QStringLiteral("warning: not kept in the calibration history: %1\n")
                                .arg(h.error));
        }
    }
    if (p.isSet(QStringLiteral("json"))) {
        QJsonObject o2 = resultJson(o, s);
        if (coefficients && (exportable || force))
            o2[QStringLiteral("coefficients")] = toJson(*coefficients);
        for (auto it = extra.begin(); it != extra.end(); ++it)
            o2[it.key()] = it.value();
        cli::out(QString::fromUtf8(QJsonDocument(o2).toJson(QJsonDocument::Indented)));
    } else {
        cli::out(text);
    }
    if (!f.determined)
        return cli::fail(
            kVerb,
            QStringLiteral("not determined: %1").arg(QString::fromStdString(f.refusal.english())),
            f.usedTrials < 2 ? cli::BadInput : cli::NotDetermined);
    if (!exportable) {
        if (force) {
            cli::err(QStringLiteral("warning: %1\n").arg(forcedBanner(why)));
            return cli::Ok;
        }
        return cli::fail(kVerb,
                         QStringLiteral("refused: not a valid calibration: %1%2")
                             .arg(why, p.isSet(QStringLiteral("output"))
                                           ? QStringLiteral(" (nothing was written)")
                                           : QString()),
                         cli::NotDetermined);
    }
    return cli::Ok;
}

/// The summary text: the fit's, the joint mode's prior sensitivity, the next placements.
QString outcomeText(const SessionFitOutcome &o, const Request &r, const LoadedSession &s,
                    const std::optional<SessionProgress> &progress)
{
    QString text = summary(o, s);
    if (o.joint && !o.joint->sensitivity.rows.empty())
        text += QStringLiteral("dependence on the fixture prior (refits against the stated "
                               "%1°):\n")
                    .arg(r.priorDeg) +
                QString::fromStdString(formatSensitivityTable(o.joint->sensitivity));
    if (progress)
        return text + cli::progressText(*progress, s.info, true, 3);
    return text + nextPlacements(o.next);
}

int run(const QStringList &args)
{
    QCommandLineParser p;
    addOptions(p);
    int code = 0;
    if (!cli::parseArgs(p, kVerb, args, code))
        return code;
    if (!cli::checkArgs(p, kVerb, QStringLiteral("SESSION.json"), {}, code))
        return code;
    Request r;
    QString error;
    if (!readRequest(p, r, error))
        return cli::fail(kVerb, error, cli::BadInput);
    LoadedSession s;
    try {
        if (p.isSet(QStringLiteral("noise"))) {
            r.opt.noise = readNoiseModelFile(p.value(QStringLiteral("noise")));
        }
        const QString manifest = p.positionalArguments().front();
        s = loadSession(manifest);
        if (s.info.trials.empty())
            return cli::fail(kVerb,
                             manifest + QStringLiteral(": trials: the session has no trials, so "
                                                       "there is nothing to fit (record the "
                                                       "trials first)"),
                             cli::BadInput);
        for (const Diagnosis &n : s.notes)
            cli::err(QStringLiteral("note: %1\n").arg(QString::fromStdString(n.english())));
        SessionFitRequest request;
        request.fit = r.opt;
        request.allowOverlap = p.isSet(QStringLiteral("allow-overlap"));
        if (r.joint) {
            request.jointPriorDeg = r.priorDeg;
            if (!r.priorGiven)
                cli::err(
                    QStringLiteral("note: no --fixture-precision given: a prior of %1° assumed\n")
                        .arg(r.priorDeg));
            request.poses = readPoses(r);
        }
        const SessionFitOutcome o =
            runSessionFit(s.info, s.samples, manifest.toStdString(), request);
        cli::warnAll(o.warnings);
        QJsonObject extra;
        std::optional<SessionProgress> progress;
        if (r.targetGiven) {
            progress = assessSession(o, s.info, s.samples, r.target);
            extra[QStringLiteral("session")] = cli::progressJson(*progress, s.info, true, 3);
        }
        if (o.joint && o.joint->fit.determined)
            extra[QStringLiteral("joint")] = jointFitInfoJson(*o.joint);
        return finish(p, o, outcomeText(o, r, s, progress), extra, s);
    } catch (const InputError &e) {
        return cli::fail(kVerb, QString::fromStdString(e.what()), cli::BadInput);
    }
}

} // namespace

ACCELCAL_VERB(fit, "fit", "fit the calibration model to a session (slides + static poses)", run);
