// accelcal static-fit: orientation-free (gravity-norm) calibration from one continuous recording
// with an initial rest and many static poses.

#include "adapters/formats/coefficients_json.h"
#include "adapters/formats/gravity_norm_coefficients.h"
#include "adapters/formats/noise_json.h"
#include "app/cli.h"
#include "core/calib/datasheet_figures.h"
#include "core/calib/gravity_norm.h"
#include "core/calib/static_intervals.h"
#include "core/calib/thermal.h"
#include "core/io/samples_csv.h"
#include "core/model/constants.h"
#include "core/model/gravity.h"

#include <Eigen/LU>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>
#include <optional>
#include <stdexcept>

using namespace accelcal;

namespace {

const QString kVerb = QStringLiteral("static-fit");

struct Options
{
    QString input;
    QString output;
    double gravity = kStandardGravity;
    QString gravitySource = QStringLiteral("standard gravity (no --gravity or --latitude given)");
    StaticDetectionSettings detection;
    GravityNormSettings fit;
    bool autoModel = true;
    SelectionCriterion criterion = SelectionCriterion::CrossValidation;
    QString sensorId;
    QString units;
    QString noiseFile;
    bool json = false;       ///< one JSON object on stdout instead of the text
    double nominalScale = 0; ///< --scale, raw units per g (0: the poses' own scale)
    bool force = false;      ///< write even a fit that is not a valid calibration, marked
};

bool gJson = false; ///< Options::json of the running command: text() prints nothing

/// The human-readable output, which --json replaces.
void text(const QString &s)
{
    if (!gJson)
        cli::out(s);
}

QString num(double v, int precision = 6)
{
    return QString::number(v, 'g', precision);
}

/// Reads a positive finite number option; false (with message) if malformed.
bool numberOption(const QCommandLineParser &p, const QString &name, double &out, QString &error)
{
    if (!p.isSet(name))
        return true;
    bool ok = false;
    out = p.value(name).toDouble(&ok);
    if (!ok || !std::isfinite(out)) {
        error = QStringLiteral("--%1: expected a number, got \"%2\"").arg(name, p.value(name));
        return false;
    }
    return true;
}

bool resolveGravity(const QCommandLineParser &p, Options &o, QString &error)
{
    if (p.isSet(QStringLiteral("gravity")) && p.isSet(QStringLiteral("latitude"))) {
        error = QStringLiteral("give either --gravity or --latitude/--altitude, not both");
        return false;
    }
    if (p.isSet(QStringLiteral("altitude")) && !p.isSet(QStringLiteral("latitude"))) {
        error = QStringLiteral("--altitude needs --latitude");
        return false;
    }
    if (p.isSet(QStringLiteral("gravity"))) {
        if (!numberOption(p, QStringLiteral("gravity"), o.gravity, error))
            return false;
        if (!(o.gravity > 9.7 && o.gravity < 9.9)) {
            error = QStringLiteral("--gravity %1 m/s^2 is not a gravity on the Earth's surface "
                                   "(expected 9.7 to 9.9)")
                        .arg(num(o.gravity));
            return false;
        }
        o.gravitySource = QStringLiteral("given with --gravity");
        return true;
    }
    if (!p.isSet(QStringLiteral("latitude")))
        return true;
    double lat = 0.0;
    double alt = 0.0;
    if (!numberOption(p, QStringLiteral("latitude"), lat, error) ||
        !numberOption(p, QStringLiteral("altitude"), alt, error))
        return false;
    try {
        o.gravity = normalGravity(lat, alt);
    } catch (const std::invalid_argument &e) {
        error = QStringLiteral("--latitude/--altitude: ") + QString::fromStdString(e.what());
        return false;
    }
    o.gravitySource =
        QStringLiteral("WGS-84 normal gravity at latitude %1 deg, %2 m").arg(num(lat), num(alt));
    return true;
}

bool resolveModel(const QCommandLineParser &p, Options &o, QString &error)
{
    const QString m = p.value(QStringLiteral("model"));
    o.autoModel = m == QStringLiteral("auto");
    if (!o.autoModel && !parseNormModel(m.toStdString(), o.fit.model)) {
        error = QStringLiteral("--model: unknown model \"%1\" (auto, bias, scale-bias, linear, "
                               "quadratic)")
                    .arg(m);
        return false;
    }
    const QString c = p.value(QStringLiteral("criterion"));
    if (c == QStringLiteral("cv"))
        o.criterion = SelectionCriterion::CrossValidation;
    else if (c == QStringLiteral("aic"))
        o.criterion = SelectionCriterion::Aic;
    else if (c == QStringLiteral("bic"))
        o.criterion = SelectionCriterion::Bic;
    else {
        error = QStringLiteral("--criterion: expected cv, aic or bic, got \"%1\"").arg(c);
        return false;
    }
    const QString loss = p.value(QStringLiteral("loss"));
    if (loss == QStringLiteral("huber"))
        o.fit.loss = RobustLoss::Huber;
    else if (loss == QStringLiteral("cauchy"))
        o.fit.loss = RobustLoss::Cauchy;
    else {
        error = QStringLiteral("--loss: expected huber or cauchy, got \"%1\"").arg(loss);
        return false;
    }
    if (!p.isSet(QStringLiteral("robust")) && !p.isSet(QStringLiteral("loss")))
        o.fit.loss = RobustLoss::None;
    return true;
}

void addOptions(QCommandLineParser &p)
{
    p.addPositionalArgument(QStringLiteral("SAMPLES"),
                            QStringLiteral("Samples file (t,ex,ey,ez CSV or whitespace t x y z)."));
    p.addOptions({
        {{QStringLiteral("o"), QStringLiteral("output")},
         QStringLiteral("Write the coefficients JSON here."),
         QStringLiteral("C.json")},
        {QStringLiteral("gravity"), QStringLiteral("Local gravity in m/s^2."), QStringLiteral("G")},
        {QStringLiteral("latitude"), QStringLiteral("Geodetic latitude (deg): WGS-84 gravity."),
         QStringLiteral("L")},
        {QStringLiteral("altitude"), QStringLiteral("Height above the ellipsoid (m), default 0."),
         QStringLiteral("H")},
        {QStringLiteral("init-static"), QStringLiteral("Initial rest in s (default 50)."),
         QStringLiteral("S")},
        {QStringLiteral("window"), QStringLiteral("Variance window in s (default 1)."),
         QStringLiteral("S")},
        {QStringLiteral("threshold-factor"),
         QStringLiteral("Static threshold, times the rest's q99 variance (default 2.5)."),
         QStringLiteral("K")},
        {QStringLiteral("min-duration"), QStringLiteral("Shortest pose in s (default 1)."),
         QStringLiteral("S")},
        {QStringLiteral("model"),
         QStringLiteral("auto (select), bias, scale-bias, linear, quadratic (refused)."),
         QStringLiteral("M"), QStringLiteral("auto")},
        {QStringLiteral("criterion"), QStringLiteral("Model selection: cv, aic or bic."),
         QStringLiteral("C"), QStringLiteral("cv")},
        {QStringLiteral("robust"), QStringLiteral("Robust loss (Huber) against bad poses.")},
        {QStringLiteral("loss"), QStringLiteral("Robust loss: huber or cauchy (implies --robust)."),
         QStringLiteral("L"), QStringLiteral("huber")},
        {QStringLiteral("sensor-id"), QStringLiteral("Sensor id for the coefficients file."),
         QStringLiteral("ID")},
        {QStringLiteral("units"), QStringLiteral("Raw units (default counts)."),
         QStringLiteral("U"), QStringLiteral("counts")},
        {QStringLiteral("noise"),
         QStringLiteral("Noise model from accelcal noise --json (raw units): weight each pose "
                        "by its rest-mean σ and take the uncertainties from it."),
         QStringLiteral("NOISE.json")},
        {QStringLiteral("json"),
         QStringLiteral("Print one JSON object on stdout (model, selection, what to add) "
                        "instead of the text.")},
        {QStringLiteral("scale"),
         QStringLiteral("Nominal scale in raw units per g (datasheet sensitivity, e.g. 16384): a "
                        "sensitivity more than 20 % from it is refused (default: the poses' own "
                        "scale)."),
         QStringLiteral("N")},
        {QStringLiteral("force"),
         QStringLiteral("Write even a fit that is not a valid calibration (not converged, a "
                        "sensitivity 20 % off, residual RMS above 3 % of g): the file then says "
                        "NOT A VALID CALIBRATION on its first line.")},
    });
}

bool readOptions(const QCommandLineParser &p, Options &o, QString &error)
{
    const QStringList pos = p.positionalArguments();
    if (pos.size() != 1) {
        error = QStringLiteral("expected one SAMPLES file (see accelcal static-fit --help)");
        return false;
    }
    o.input = pos.front();
    o.output = p.value(QStringLiteral("output"));
    o.sensorId = p.isSet(QStringLiteral("sensor-id")) ? p.value(QStringLiteral("sensor-id"))
                                                      : QFileInfo(o.input).completeBaseName();
    o.units = p.value(QStringLiteral("units"));
    o.noiseFile = p.value(QStringLiteral("noise"));
    o.json = p.isSet(QStringLiteral("json"));
    o.force = p.isSet(QStringLiteral("force"));
    if (!numberOption(p, QStringLiteral("scale"), o.nominalScale, error))
        return false;
    if (p.isSet(QStringLiteral("scale")) && !(o.nominalScale > 0.0)) {
        error = QStringLiteral("--scale %1: expected raw units per g, above 0")
                    .arg(p.value(QStringLiteral("scale")));
        return false;
    }
    StaticDetectionSettings &d = o.detection;
    return resolveGravity(p, o, error) && resolveModel(p, o, error) &&
           numberOption(p, QStringLiteral("init-static"), d.initStaticSeconds, error) &&
           numberOption(p, QStringLiteral("window"), d.windowSeconds, error) &&
           numberOption(p, QStringLiteral("threshold-factor"), d.thresholdFactor, error) &&
           numberOption(p, QStringLiteral("min-duration"), d.minDurationSeconds, error);
}

void printIntervals(const StaticDetection &det)
{
    text(QStringLiteral("rest noise: median window variance %1, q99 %2 (raw units^2, "
                        "sum of axes); threshold %3; window %4 samples\n")
             .arg(num(det.restMedianVariance), num(det.restQ99Variance), num(det.threshold))
             .arg(2 * det.halfWidth + 1));
    for (const Diagnosis &n : det.notes)
        text(QStringLiteral("note: ") + QString::fromStdString(n.english()) + QLatin1Char('\n'));
    text(QStringLiteral("static intervals: %1\n").arg(det.intervals.size()));
    text(QStringLiteral("   #  t_begin[s]    t_end[s]  dur[s]  samples          mean_x       "
                        "   mean_y          mean_z\n"));
    int k = 0;
    for (const StaticInterval &iv : det.intervals) {
        text(QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8%9\n")
                 .arg(k++, 4)
                 .arg(iv.tBegin, 11, 'f', 3)
                 .arg(iv.tEnd, 11, 'f', 3)
                 .arg(iv.duration(), 7, 'f', 2)
                 .arg(iv.count(), 8)
                 .arg(iv.mean.x(), 15, 'g', 9)
                 .arg(iv.mean.y(), 15, 'g', 9)
                 .arg(iv.mean.z(), 15, 'g', 9)
                 .arg(iv.initialRest ? QStringLiteral("  (initial rest)") : QString()));
    }
    text(QString::fromStdString(
             temperatureSpanText(intervalsTemperatureSpan(det.intervals), "the poses")) +
         QLatin1Char('\n'));
}

QString withSigma(double v, double s)
{
    return QStringLiteral("%1 ± %2").arg(v, 14, 'g', 8).arg(s, -10, 'g', 3);
}

void printParameters(const GravityNormFit &f, const Options &o)
{
    const Mat3 T = f.sensor.T();
    const Vec3 b = f.sensor.b();
    text(QStringLiteral("gravity-norm residual RMS %1 m/s^2 over %2 poses (uncalibrated norm "
                        "spread %3 m/s^2); %4 LM iterations, condition %5\n")
             .arg(num(f.rms, 4))
             .arg(f.residuals.size())
             .arg(num(f.rawNormSpread, 4))
             .arg(f.iterations)
             .arg(num(f.condition, 3)));
    text(QStringLiteral("T [m/s^2 per %1] (upper triangular: output x = sensor x, output y in "
                        "the sensor's x-y plane), 1 sigma:\n")
             .arg(o.units));
    for (int r = 0; r < 3; ++r) {
        QString line = QStringLiteral("  ");
        for (int c = 0; c < 3; ++c)
            line += withSigma(T(r, c), f.sigma(r, theta_cols::T + c)) + QStringLiteral("  ");
        text(line + QLatin1Char('\n'));
    }
    text(QStringLiteral("b [m/s^2]:\n"));
    for (int r = 0; r < 3; ++r)
        text(QStringLiteral("  ") + withSigma(b(r), f.sigma(r, theta_cols::b)) + QLatin1Char('\n'));
    const Mat3 Ti = T.inverse();
    const Vec3 zeroG = -Ti * b;
    text(QStringLiteral("zero-g output [%1]: %2 %3 %4\n")
             .arg(o.units, num(zeroG.x(), 9), num(zeroG.y(), 9), num(zeroG.z(), 9)));
    text(QStringLiteral("sensitivity [%1 per g]: %2 %3 %4\n")
             .arg(o.units, num(o.gravity * Ti.row(0).norm(), 7),
                  num(o.gravity * Ti.row(1).norm(), 7), num(o.gravity * Ti.row(2).norm(), 7)));
    const auto skew = [&](int i, int j) {
        return num(nonOrthogonalityRad(Ti.row(i).transpose(), Ti.row(j).transpose()) / kDegToRad,
                   4);
    };
    text(QStringLiteral("sensing-axis non-orthogonality [deg]: xy %1, xz %2, yz %3\n")
             .arg(skew(0, 1), skew(0, 2), skew(1, 2)));
}

int runFit(const Options &o)
{
    GravityNormRequest request;
    request.fit = o.fit;
    request.fit.gravity = o.gravity;
    request.autoModel = o.autoModel;
    request.criterion = o.criterion;
    request.nominalScale = o.nominalScale;
    request.sensorId = o.sensorId.toStdString();
    request.units = o.units.toStdString();
    if (!o.noiseFile.isEmpty())
        request.noise = readNoiseModelFile(o.noiseFile);
    const CsvReadResult csv = readSamplesCsv(o.input.toStdString());
    for (const Diagnosis &n : csv.notes)
        text(QStringLiteral("note: ") + QString::fromStdString(n.english()) + QLatin1Char('\n'));
    const StaticDetection det = [&] {
        try {
            return detectStaticIntervals(csv.samples, o.detection);
        } catch (const InputError &e) { // "static detection: the recording has only 1 samples"
            throw InputError(o.input.toStdString(), e.what());
        }
    }();
    printIntervals(det);
    text(QStringLiteral("gravity: %1 m/s^2, %2\n").arg(num(o.gravity, 8), o.gravitySource));
    if (request.noise)
        text(QStringLiteral("noise model: %1 (pose weights and uncertainties from it)\n")
                 .arg(o.noiseFile));
    const GravityNormOutcome out = runGravityNormFit(det.intervals, det.samplePeriod, request);
    if (out.selection)
        text(QStringLiteral("model selection:\n") +
             QString::fromStdString(formatSelectionTable(*out.selection)));
    // Said on stderr even with --json: the user asked for a richer model than the data allow.
    if (out.advice.needed)
        cli::err(QStringLiteral("static-fit: note: ") +
                 QString::fromStdString(out.advice.message.english()) + QLatin1Char('\n'));
    if (!out.refusal.empty())
        return cli::fail(kVerb, QString::fromStdString(out.refusal.english()), cli::NotDetermined);
    const GravityNormFit &f = out.fit;
    const std::optional<CoefficientsFile> coefficients =
        gravityNormCoefficientsOf(out, det.intervals, request);
    text(QStringLiteral("model: %1\n").arg(QString::fromStdString(toString(f.model))));
    printParameters(f, o);
    for (const std::string &n : f.notes)
        text(QStringLiteral("note: ") + QString::fromStdString(n) + QLatin1Char('\n'));
    if (request.noise)
        text(QStringLiteral("chi2/dof against the noise model: %1\n").arg(num(f.chi2PerDof, 3)));
    const QString why = QString::fromStdString(out.notValid());
    if (!why.isEmpty() && !o.force)
        return cli::fail(kVerb,
                         QStringLiteral("refused: not a valid calibration: %1 (nothing was "
                                        "written; --force writes it, marked)")
                             .arg(why),
                         cli::NotDetermined);
    if (!why.isEmpty())
        cli::err(QStringLiteral("warning: %1\n").arg(forcedBanner(why)));
    if (!o.output.isEmpty()) {
        QString error;
        if (!writeCoefficientsFile(o.output, *coefficients, error))
            return cli::fail(kVerb, error, cli::Failure);
        text(QStringLiteral("wrote %1\n").arg(o.output));
    }
    if (o.json) {
        QJsonObject j = coefficients->fit;
        if (out.selection) {
            QJsonArray rows;
            for (const ModelSelectionRow &r : out.selection->rows) {
                QJsonObject row{
                    {QStringLiteral("model"), QString::fromStdString(toString(r.model))},
                    {QStringLiteral("parameters"), r.parameters},
                    {QStringLiteral("determined"), r.determined}};
                if (r.determined) {
                    row[QStringLiteral("rms_mps2")] = r.rms;
                    row[QStringLiteral("aic")] = r.aic;
                    row[QStringLiteral("bic")] = r.bic;
                }
                if (r.determined && std::isfinite(r.cvRms))
                    row[QStringLiteral("cv_rms_mps2")] = r.cvRms;
                if (!r.note.empty())
                    row[QStringLiteral("note")] = QString::fromStdString(r.note);
                rows.append(row);
            }
            j[QStringLiteral("model_selection")] = rows;
        }
        if (!o.output.isEmpty())
            j[QStringLiteral("output")] = o.output;
        if (!why.isEmpty())
            j[QStringLiteral("forced")] = forcedBanner(why);
        cli::out(QString::fromUtf8(QJsonDocument(j).toJson(QJsonDocument::Compact) + '\n'));
    }
    return cli::Ok;
}

int staticFit(const QStringList &args)
{
    QCommandLineParser parser;
    addOptions(parser);
    int code = 0;
    if (!cli::parseArgs(parser, kVerb, args, code))
        return code;
    Options o;
    QString error;
    if (!readOptions(parser, o, error))
        return cli::fail(kVerb, error, cli::BadInput);
    gJson = o.json;
    try {
        return runFit(o);
    } catch (const InputError &e) {
        return cli::fail(kVerb, QString::fromStdString(e.what()), cli::BadInput);
    }
}

} // namespace

ACCELCAL_VERB(static_fit, "static-fit",
              "orientation-free gravity-norm calibration from static poses in one recording",
              staticFit);
