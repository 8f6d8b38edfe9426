// accelcal export --to TARGET: the calibration in another tool's own parameters (docs/formats.md,
// "Exports to other tools"), with what that tool's correction cannot carry measured against the
// calibration's own U (docs/physics.md §10) and refused above it unless --force.
#include "accelcal_version.h"
#include "adapters/formats/coefficients_json.h"
#include "adapters/formats/fit_coefficients.h"
#include "adapters/formats/noise_json.h"
#include "app/cli.h"
#include "core/base/input_error.h"
#include "core/export/reduced_model.h"
#include "core/export/target_files.h"
#include "core/model/constants.h"

#include <QFileInfo>

#include <cmath>
#include <limits>

using namespace accelcal;

namespace {

const QString kVerb = QStringLiteral("export");

enum class Target { ArduPilot, Px4, Betaflight, Inav, Kalibr, Ros, Imucal };

/// What each target is called and what its correction is (docs/formats.md).
struct TargetInfo
{
    Target target;
    const char *name;  ///< --to NAME
    const char *shown; ///< in messages: "ArduPilot's offset + scale model"
    const char *left;  ///< what it leaves uncorrected
    GainForm form;
    bool driverScaled; ///< its input is the raw output scaled by a nominal (needs one)
    bool corrects;     ///< carries a correction (a residual to judge); else noise only
};

const TargetInfo kTargets[] = {
    {Target::ArduPilot, "ardupilot", "ArduPilot's offset + scale model",
     "cross-axis and nonlinearity", GainForm::Diagonal, true, true},
    {Target::Px4, "px4", "PX4's offset + scale model", "cross-axis and nonlinearity",
     GainForm::Diagonal, true, true},
    {Target::Betaflight, "betaflight", "Betaflight's offset-only model",
     "scale, cross-axis and nonlinearity", GainForm::Fixed, true, true},
    {Target::Inav, "inav", "iNav's integer zero + gain model", "cross-axis and nonlinearity",
     GainForm::Diagonal, true, true},
    {Target::Kalibr, "kalibr", "Kalibr's imu.yaml", "", GainForm::Full, false, false},
    {Target::Ros, "ros", "the ROS covariance", "", GainForm::Full, false, false},
    {Target::Imucal, "imucal", "imucal's full linear (Ferraris) model", "nonlinearity",
     GainForm::Full, false, true},
};

const TargetInfo *findTarget(const QString &name)
{
    for (const TargetInfo &t : kTargets)
        if (name == QLatin1String(t.name))
            return &t;
    return nullptr;
}

QString targetNames()
{
    QStringList names;
    for (const TargetInfo &t : kTargets)
        names << QLatin1String(t.name);
    return names.join(QStringLiteral(", "));
}

/// The firmwares' standard gravity (ArduPilot GRAVITY_MSS, PX4 CONSTANTS_ONE_G), m/s²: their
/// drivers scale raw counts by it, and 1 g and mg here mean it.
constexpr double kG = kStandardGravity;

struct Options
{
    double nominalScale = 0.0; ///< raw units per g; 0: the file's
    double lsbPerG = 0.0;      ///< Betaflight / iNav driver's acc_1G
    double rateHz = 0.0;
    double accelRandomWalk = -1.0, gyroNoiseDensity = -1.0, gyroRandomWalk = -1.0;
    long long px4DeviceId = -1;
};

bool readOptions(const QCommandLineParser &p, Options &o, QString &error)
{
    const cli::Range positive{0.0, 1e9, true, false};
    return cli::realOption(p, QStringLiteral("nominal-scale"), positive, o.nominalScale, error) &&
           cli::realOption(p, QStringLiteral("lsb-per-g"), positive, o.lsbPerG, error) &&
           cli::realOption(p, QStringLiteral("rate"), positive, o.rateHz, error) &&
           cli::realOption(p, QStringLiteral("accel-random-walk"), positive, o.accelRandomWalk,
                           error) &&
           cli::realOption(p, QStringLiteral("gyro-noise-density"), positive, o.gyroNoiseDensity,
                           error) &&
           cli::realOption(p, QStringLiteral("gyro-random-walk"), positive, o.gyroRandomWalk,
                           error) &&
           cli::intOption(p, QStringLiteral("px4-device-id"), 1, 4294967295LL, o.px4DeviceId,
                          error);
}

/// The raw units per g the target's driver divides by: --nominal-scale, else the file's
/// (fit.datasheet_figures.nominal_scale). 0 when neither says.
double nominalScaleOf(const CoefficientsFile &c, const QString &input, const Options &o)
{
    const std::optional<DatasheetFigures> d = datasheetFiguresFromJson(c.fit, input.toStdString());
    const double stated = d && d->hasNominal ? d->nominalScale : 0.0;
    if (o.nominalScale > 0.0) {
        if (stated > 0.0 && std::abs(stated - o.nominalScale) > 1e-9 * stated)
            cli::err(QStringLiteral("note: --nominal-scale %1 is not the %2 raw units per g %3 "
                                    "states; the driver's is used\n")
                         .arg(o.nominalScale, 0, 'g', 9)
                         .arg(stated, 0, 'g', 9)
                         .arg(QFileInfo(input).fileName()));
        return o.nominalScale;
    }
    return stated;
}

/// The noise model Kalibr's densities come from, raw units, with the sample rate (Hz, 0 when
/// unknown): --noise NOISE.json, else the one the fit recorded (fit.noise_model).
bool noiseOf(const QCommandLineParser &p, const CoefficientsFile &c, const QString &input,
             NoiseModel &model, double &rateHz)
{
    rateHz = 0.0;
    if (p.isSet(QStringLiteral("noise"))) {
        const NoiseFile f = readNoiseFile(p.value(QStringLiteral("noise")));
        model = f.model;
        rateHz = 1.0 / f.samplePeriodS;
        return true;
    }
    if (!c.fit.contains(QStringLiteral("noise_model")))
        return false;
    model = noiseTermsFromJson(
        json::requireObject(c.fit, QStringLiteral("noise_model"),
                            json::Path(input.toStdString()).key(QStringLiteral("fit"))),
        input.toStdString(), "fit.noise_model");
    return true;
}

/// The residual's sentence: "ArduPilot's offset + scale model leaves 3.4 mg (worst, 1 g) of
/// cross-axis and nonlinearity uncorrected".
QString residualSentence(const TargetInfo &t, double mg, const ThermalModel *thermal)
{
    const QString range = thermal ? QStringLiteral(", over %1 to %2 °C")
                                        .arg(thermal->minC, 0, 'f', 1)
                                        .arg(thermal->maxC, 0, 'f', 1)
                                  : QString();
    return QStringLiteral("%1 leaves %2 mg (worst, 1 g%3) of %4%5 uncorrected")
        .arg(QLatin1String(t.shown))
        .arg(mg, 0, 'f', mg < 10.0 ? 2 : 1)
        .arg(range, QLatin1String(t.left),
             thermal ? QStringLiteral(" and of thermal drift it does not carry") : QString());
}

/// The header every file starts with.
ExportHeader headerOf(const CoefficientsFile &c, const QString &input)
{
    ExportHeader h;
    h.sensorId = c.sensorId.toStdString();
    h.source = QFileInfo(input).fileName().toStdString();
    h.software = ACCELCAL_SOFTWARE;
    h.createdUtc = c.createdUtc.toStdString();
    if (!c.forced.isEmpty())
        h.forced.push_back(forcedBanner(c.forced).toStdString());
    return h;
}

/// The correction a target stores, fitted and rounded as the target keeps it; its residual.
struct Fitted
{
    ReducedCorrection correction;
    std::array<long, 3> trims{0, 0, 0}, gains{4096, 4096, 4096}; ///< Betaflight / iNav integers
    bool thermalCarried = false;
};

Fitted fitTarget(const TargetInfo &t, const CoefficientsFile &c, double k, double lsbPerG)
{
    Fitted out;
    const ThermalModel *thermal = c.thermal ? &*c.thermal : nullptr;
    // ArduPilot clamps the calibration temperature to [TMIN, TMAX] too: a reference outside the
    // range would move its polynomial (AP_InertialSensor_tempcal.cpp correct_sensor()).
    const bool carries = thermal && (t.target == Target::Px4 || (t.target == Target::ArduPilot &&
                                                                 thermal->refC >= thermal->minC &&
                                                                 thermal->refC <= thermal->maxC));
    const double fixedGain = t.form == GainForm::Fixed ? kG / lsbPerG : 0.0;
    out.correction =
        fitReducedCorrection(c.model, t.form, k, kG, carries ? thermal : nullptr, fixedGain);
    out.thermalCarried = carries;
    ReducedCorrection &r = out.correction;
    if (t.target == Target::Betaflight || t.target == Target::Inav) {
        for (std::size_t i = 0; i < 3; ++i) {
            const int a = static_cast<int>(i);
            out.trims[i] = roundedTrim(r.offset[a]);
            r.offset[a] = static_cast<double>(out.trims[i]);
            if (t.target == Target::Inav) {
                // f = g/acc_1G · (x − zero)·gain/4096 (acceleration.c): scale = M·acc_1G/g.
                out.gains[i] = inavGain(r.gain(a, a) * lsbPerG / kG);
                r.gain(a, a) = kG / lsbPerG * static_cast<double>(out.gains[i]) / 4096.0;
            }
        }
    }
    return out;
}

/// Kalibr's accelerometer density: the raw density propagated through T per output axis,
/// √(Σ_j T_ij² N_j²), the largest of the three (Kalibr takes one value for all axes).
double kalibrAccelDensity(const CoefficientsFile &c, const NoiseModel &n)
{
    const Vec3 out =
        (c.model.T().array().square().matrix() * n.whiteNoiseDensity.array().square().matrix())
            .cwiseSqrt();
    return out.maxCoeff();
}

int run(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Write the calibration as another tool's parameters: ardupilot (.param), px4 (QGC params "
        "file), betaflight and inav (CLI lines), kalibr (imu.yaml), ros (sensor_msgs/Imu "
        "covariance), imucal (Ferraris JSON). The residual a tool's simpler correction leaves "
        "is printed and, above the calibration's own U, refused unless --force."));
    p.addPositionalArgument(QStringLiteral("COEFFS.json"), QStringLiteral("Coefficients JSON."));
    p.addOptions({
        {QStringLiteral("to"), QStringLiteral("The target: %1.").arg(targetNames()),
         QStringLiteral("TARGET")},
        {{QStringLiteral("o"), QStringLiteral("output")},
         QStringLiteral("File to write (default: standard output)."),
         QStringLiteral("FILE")},
        {QStringLiteral("force"),
         QStringLiteral("Write even when the target leaves more than U uncorrected, or from "
                        "coefficients exported with --force: the file's first lines say so.")},
        {QStringLiteral("nominal-scale"),
         QStringLiteral("Raw units per g the flight controller's driver divides by (default: the "
                        "file's nominal_scale)."),
         QStringLiteral("N")},
        {QStringLiteral("lsb-per-g"),
         QStringLiteral("betaflight, inav: the driver's acc_1G, LSB per g at its range "
                        "(required)."),
         QStringLiteral("N")},
        {QStringLiteral("px4-device-id"),
         QStringLiteral("px4: the accelerometer's device id, written as CAL_ACC0_ID and TC_A0_ID."),
         QStringLiteral("ID")},
        {QStringLiteral("noise"),
         QStringLiteral("kalibr: the accelcal noise --json file of a static recording (default: "
                        "the noise model the fit used)."),
         QStringLiteral("NOISE.json")},
        {QStringLiteral("rate"),
         QStringLiteral("kalibr: the IMU's rate, Hz (default: the noise file's)."),
         QStringLiteral("HZ")},
        {QStringLiteral("accel-random-walk"),
         QStringLiteral("kalibr: the accelerometer's bias random walk, m/s^3/sqrt(Hz) "
                        "(required: AccelCal's noise model has none)."),
         QStringLiteral("X")},
        {QStringLiteral("gyro-noise-density"),
         QStringLiteral("kalibr: the gyroscope's noise density, rad/s/sqrt(Hz) (required)."),
         QStringLiteral("X")},
        {QStringLiteral("gyro-random-walk"),
         QStringLiteral("kalibr: the gyroscope's bias random walk, rad/s^2/sqrt(Hz) (required)."),
         QStringLiteral("X")},
        {QStringLiteral("rostopic"), QStringLiteral("kalibr: the IMU's ROS topic (default /imu0)."),
         QStringLiteral("TOPIC")},
    });
    int code = 0;
    if (!cli::parseArgs(p, kVerb, args, code))
        return code;
    if (!cli::checkArgs(p, kVerb, QStringLiteral("COEFFS.json"),
                        {{QStringLiteral("to"), QStringLiteral("--to TARGET")}}, code))
        return code;
    const TargetInfo *t = findTarget(p.value(QStringLiteral("to")));
    if (!t)
        return cli::fail(kVerb,
                         QStringLiteral("unknown --to '%1' (expected %2)")
                             .arg(p.value(QStringLiteral("to")), targetNames()),
                         cli::BadInput);
    Options o;
    QString error;
    if (!readOptions(p, o, error))
        return cli::fail(kVerb, error, cli::BadInput);
    const QString input = p.positionalArguments().front();
    const bool force = p.isSet(QStringLiteral("force"));
    try {
        const CoefficientsFile c = readCoefficientsFile(input);
        if (!cli::acceptCoefficients(kVerb, c, input, force, code))
            return code;
        ExportHeader h = headerOf(c, input);
        const ThermalModel *thermal = c.thermal ? &*c.thermal : nullptr;
        if (t->target == Target::Ros) {
            const auto axes = axisUncertaintyAt1gFromJson(c.fit, input.toStdString());
            if (!axes)
                return cli::fail(kVerb,
                                 QStringLiteral("%1 states no expanded uncertainty per axis at 1 g "
                                                "(re-export it with this version's fit)")
                                     .arg(input),
                                 cli::BadInput);
            Mat3 cov = Mat3::Zero();
            for (int i = 0; i < 3; ++i) {
                const StoredAxisUncertainty &a = (*axes)[static_cast<std::size_t>(i)];
                const double u = a.worstMps2 / a.coverageFactor;
                cov(i, i) = a.sampleNoiseSigmaMps2 * a.sampleNoiseSigmaMps2 + u * u;
            }
            h.notes.push_back("diagonal: one raw sample's noise variance plus (U/k)^2, U the "
                              "worst over orientations at 1 g, for data calibrated by AccelCal "
                              "(accelcal apply, export-c); axes unknown to each other: 0");
            return cli::writeTextOutput(p, kVerb, rosCovarianceYaml(cov, h),
                                        QLatin1String(t->name));
        }
        if (t->target == Target::Kalibr) {
            NoiseModel noise;
            double rate = 0.0;
            if (!noiseOf(p, c, input, noise, rate))
                return cli::fail(kVerb,
                                 QStringLiteral("kalibr needs the noise: give --noise NOISE.json "
                                                "(accelcal noise --json of a static recording); "
                                                "%1's fit used none")
                                     .arg(input),
                                 cli::BadInput);
            if (o.rateHz > 0.0)
                rate = o.rateHz;
            if (!(rate > 0.0))
                return cli::fail(kVerb,
                                 QStringLiteral("kalibr needs the IMU's rate: give --rate HZ"),
                                 cli::BadInput);
            // Kalibr's random walks are not in AccelCal's noise model (white noise and bias
            // instability only) and it calibrates no gyroscope: the user states them.
            for (const auto &[name, value] : {std::pair{"accel-random-walk", o.accelRandomWalk},
                                              std::pair{"gyro-noise-density", o.gyroNoiseDensity},
                                              std::pair{"gyro-random-walk", o.gyroRandomWalk}})
                if (!(value > 0.0))
                    return cli::fail(kVerb,
                                     QStringLiteral("kalibr's imu.yaml needs --%1: AccelCal "
                                                    "measures no bias random walk and no "
                                                    "gyroscope, and writes no number it did not "
                                                    "measure")
                                         .arg(QLatin1String(name)),
                                     cli::BadInput);
            KalibrNoise n;
            n.accelNoiseDensity = kalibrAccelDensity(c, noise);
            n.accelRandomWalk = o.accelRandomWalk;
            n.gyroNoiseDensity = o.gyroNoiseDensity;
            n.gyroRandomWalk = o.gyroRandomWalk;
            n.updateRateHz = rate;
            n.rostopic = p.isSet(QStringLiteral("rostopic"))
                             ? p.value(QStringLiteral("rostopic")).toStdString()
                             : "/imu0";
            h.notes.push_back("accelerometer_noise_density: AccelCal's white-noise density "
                              "through T, the largest axis; for data calibrated by AccelCal "
                              "(Kalibr's imu.yaml carries no calibration). The random walks and "
                              "the gyroscope's figures are the user's");
            return cli::writeTextOutput(p, kVerb, kalibrImuYaml(n, h), QLatin1String(t->name));
        }
        double k = 1.0;
        if (t->driverScaled) {
            const double nominal = nominalScaleOf(c, input, o);
            if (!(nominal > 0.0))
                return cli::fail(kVerb,
                                 QStringLiteral("%1 states no nominal scale: give --nominal-scale "
                                                "N, the raw units per g the flight controller's "
                                                "driver divides by")
                                     .arg(input),
                                 cli::BadInput);
            if (t->form == GainForm::Fixed || t->target == Target::Inav) {
                if (!(o.lsbPerG > 0.0))
                    return cli::fail(kVerb,
                                     QStringLiteral("%1 needs --lsb-per-g N, its driver's acc_1G "
                                                    "(LSB per g at the range it sets)")
                                         .arg(QLatin1String(t->name)),
                                     cli::BadInput);
                k = o.lsbPerG / nominal; // the driver's LSB per raw unit
            } else {
                k = kG / nominal; // m/s² per raw unit
            }
        }
        const Fitted fitted = fitTarget(*t, c, k, o.lsbPerG);
        const ReducedCorrection &r = fitted.correction;
        if (t->form == GainForm::Diagonal)
            for (int i = 0; i < 3; ++i)
                if (!(r.gain(i, i) > 0.0))
                    return cli::fail(kVerb,
                                     QStringLiteral("the %1 axis's scale is %2: the sensor's axis "
                                                    "points against the board's (this export "
                                                    "assumes they are the same)")
                                         .arg(QLatin1Char("xyz"[i]))
                                         .arg(r.gain(i, i)),
                                     cli::BadInput);
        const ReducedResidual res = reducedResidual(c.model, r, kG, thermal);
        const double mg = res.worstMps2 / (1e-3 * kG);
        const QString sentence = residualSentence(*t, mg, thermal);
        const std::optional<WorstUncertainty> u =
            worstUncertaintyFromJson(c.fit, input.toStdString());
        QString verdict;
        if (!u)
            verdict = QStringLiteral("%1 states no expanded uncertainty U to judge it against "
                                     "(re-export it with this version's fit)")
                          .arg(QFileInfo(input).fileName());
        else if (mg > u->mg)
            verdict = QStringLiteral("more than the calibration's own U = %1 mg (k = %2, worst, "
                                     "1 g)")
                          .arg(u->mg, 0, 'f', 2)
                          .arg(u->coverageFactor);
        if (!verdict.isEmpty()) {
            if (!force)
                return cli::fail(kVerb,
                                 QStringLiteral("refused: %1, %2 (nothing was written; give "
                                                "--force to write it anyway)")
                                     .arg(sentence, verdict),
                                 cli::NotDetermined);
            cli::err(QStringLiteral("warning: %1, %2; written because of --force, and the file "
                                    "says so\n")
                         .arg(sentence, verdict));
            h.forced.push_back(
                QStringLiteral("FORCED (--force): %1, %2").arg(sentence, verdict).toStdString());
        } else {
            cli::err(QStringLiteral("%1; within U = %2 mg (k = %3)\n")
                         .arg(sentence)
                         .arg(u->mg, 0, 'f', 2)
                         .arg(u->coverageFactor));
        }
        h.notes.push_back(sentence.toStdString());
        h.notes.push_back("assumes the sensor's axes are the board's (no rotation); specific "
                          "force along them, +g on the axis pointing up at rest");
        if (thermal && !fitted.thermalCarried)
            h.notes.push_back("the thermal model is not carried (no form for it here)");
        else if (thermal && thermal->hasSensitivity())
            h.notes.push_back("the thermal model's offset drift is carried, its sensitivity "
                              "drift is not");
        std::string text;
        switch (t->target) {
        case Target::ArduPilot:
            // AP_InertialSensor_Params.cpp: ACCOFFS within ±3.5 m/s², ACCSCAL within 0.8…1.2.
            for (int i = 0; i < 3; ++i)
                if (std::abs(r.offset[i]) > 3.5 || r.gain(i, i) < 0.8 || r.gain(i, i) > 1.2)
                    cli::err(QStringLiteral("warning: the %1 axis's INS_ACCOFFS %2 m/s² or "
                                            "INS_ACCSCAL %3 is outside ArduPilot's range (±3.5, "
                                            "0.8 to 1.2): is --nominal-scale the driver's?\n")
                                 .arg(QLatin1Char("xyz"[i]))
                                 .arg(r.offset[i], 0, 'g', 4)
                                 .arg(r.gain(i, i), 0, 'g', 4));
            text = ardupilotParams(r, h);
            break;
        case Target::Px4:
            if (o.px4DeviceId < 0)
                cli::err(QStringLiteral("note: without --px4-device-id the file sets no "
                                        "CAL_ACC0_ID: PX4 applies slot 0 only to the "
                                        "accelerometer whose id it already holds\n"));
            text = px4Params(r,
                             o.px4DeviceId < 0 ? std::nullopt
                                               : std::optional<std::uint32_t>(
                                                     static_cast<std::uint32_t>(o.px4DeviceId)),
                             h);
            break;
        case Target::Betaflight:
            text = betaflightCli(fitted.trims, h);
            break;
        case Target::Inav:
            text = inavCli(fitted.trims, fitted.gains, h);
            break;
        case Target::Imucal:
            text = imucalJson(r, c.units.toStdString(), h);
            break;
        case Target::Kalibr:
        case Target::Ros:
            break;
        }
        return cli::writeTextOutput(p, kVerb, text, QLatin1String(t->name));
    } catch (const InputError &e) {
        return cli::fail(kVerb, QString::fromStdString(e.what()), cli::BadInput);
    } catch (const std::invalid_argument &e) {
        return cli::fail(kVerb, input + QStringLiteral(": ") + QString::fromStdString(e.what()),
                         cli::BadInput);
    }
}

} // namespace

ACCELCAL_VERB(export_targets, "export",
              "write the calibration as ArduPilot, PX4, Betaflight, iNav, Kalibr, ROS or imucal "
              "parameters",
              run);
