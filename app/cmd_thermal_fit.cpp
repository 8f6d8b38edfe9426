// accelcal thermal-fit: learn the offset (and optionally sensitivity) drift with temperature from
// a soak recording, and add it to a coefficients file (docs/physics.md §9).
#include "adapters/formats/coefficients_json.h"
#include "adapters/usecase/thermal_fit.h"
#include "app/cli.h"
#include "core/io/samples_csv.h"
#include "core/model/constants.h"

#include <QFileInfo>

using namespace accelcal;

namespace {

const QString kVerb = QStringLiteral("thermal-fit");

int run(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Fit the drift of the calibrated output with temperature from a soak recording (the "
        "sensor still in one or a few poses while it warms or cools, samples with temp_c), and "
        "write the coefficients with a 'thermal' object."));
    p.addPositionalArgument(QStringLiteral("COEFFS"),
                            QStringLiteral("Coefficients JSON of the base calibration."));
    p.addPositionalArgument(QStringLiteral("SOAK"),
                            QStringLiteral("Samples CSV of the soak (t,ex,ey,ez,temp_c)."));
    p.addOptions({
        {{QStringLiteral("o"), QStringLiteral("output")},
         QStringLiteral("Coefficients JSON to write (the base file and its thermal model)."),
         QStringLiteral("FILE")},
        {QStringLiteral("order"),
         QStringLiteral("Polynomial order 1-3 (default: chosen by cross-validation among what "
                        "the soak's temperature swing allows, 5 °C per order)."),
         QStringLiteral("N")},
        {QStringLiteral("sensitivity"),
         QStringLiteral("Also fit the sensitivity drift (needs poses that load each axis "
                        "differently, e.g. each axis up and down).")},
        {QStringLiteral("reference"),
         QStringLiteral("Reference temperature, °C (default: the mean of the base calibration's "
                        "rests)."),
         QStringLiteral("C")},
        {QStringLiteral("block"),
         QStringLiteral("Averaging block within a still stretch, s (default 10)."),
         QStringLiteral("S")},
        {QStringLiteral("init-static"),
         QStringLiteral("Still time at the start of the soak, s (default 20)."),
         QStringLiteral("S")},
        {QStringLiteral("force"),
         QStringLiteral("Accept a base file exported with --force (the output stays marked).")},
    });
    int code = 0;
    if (!cli::parseArgs(p, kVerb, args, code))
        return code;
    if (p.positionalArguments().size() != 2 || !p.isSet(QStringLiteral("output")))
        return cli::fail(
            kVerb, QStringLiteral("usage: accelcal thermal-fit COEFFS.json SOAK.csv -o OUT.json"),
            cli::BadInput);
    ThermalFitOptions opt;
    long long order = 0;
    QString error;
    if (!cli::intOption(p, QStringLiteral("order"), 1, 3, order, error) ||
        !cli::realOption(p, QStringLiteral("reference"), {kMinTempC, kMaxTempC}, opt.refC, error) ||
        !cli::realOption(p, QStringLiteral("block"), {1.0, 600.0}, opt.blockSeconds, error) ||
        !cli::realOption(p, QStringLiteral("init-static"), {2.0, 3600.0}, opt.initialRestSeconds,
                         error))
        return cli::fail(kVerb, error, cli::BadInput);
    opt.order = static_cast<int>(order);
    opt.sensitivity = p.isSet(QStringLiteral("sensitivity"));
    const QString coeffs = p.positionalArguments().at(0);
    const QString soakFile = p.positionalArguments().at(1);
    CoefficientsFile base;
    CsvReadResult soak;
    try {
        base = readCoefficientsFile(coeffs);
        soak = readSamplesCsv(soakFile.toStdString());
    } catch (const InputError &e) {
        return cli::fail(kVerb, QString::fromStdString(e.what()), cli::BadInput);
    }
    for (const Diagnosis &n : soak.notes)
        cli::err(QStringLiteral("note: %1\n").arg(QString::fromStdString(n.english())));
    if (!cli::acceptCoefficients(kVerb, base, coeffs, p.isSet(QStringLiteral("force")), code))
        return code;
    const ThermalFitRun r = runThermalFit(base, soak.samples, opt);
    for (const Diagnosis &n : r.notes)
        cli::err(QStringLiteral("note: %1\n").arg(QString::fromStdString(n.english())));
    const ThermalFitOutcome &o = r.outcome;
    if (!o.ok)
        return cli::fail(kVerb,
                         QStringLiteral("refused: %1 (nothing was written)")
                             .arg(QString::fromStdString(o.refusal.english())),
                         cli::NotDetermined);
    if (!writeCoefficientsFile(p.value(QStringLiteral("output")), *r.coefficients, error))
        return cli::fail(kVerb, error, cli::Failure);
    const double g = kStandardGravity;
    QString text = QStringLiteral("soak: %1 still stretch(es), %2 blocks, %3 °C swing, χ²/dof %4\n")
                       .arg(o.poses)
                       .arg(o.blocks)
                       .arg(o.swingC, 0, 'f', 1)
                       .arg(o.chi2PerDof, 0, 'f', 2);
    for (const Diagnosis &n : o.notes)
        text += QStringLiteral("%1\n").arg(QString::fromStdString(n.english()));
    for (const std::string &l : describeThermalModel(o.model, g))
        text += QString::fromStdString(l) + QLatin1Char('\n');
    text += QStringLiteral("drift over the soak (RMS, mg): x %1, y %2, z %3; left after "
                           "compensation: x %4, y %5, z %6\n")
                .arg(1e3 * o.driftRms.x() / g, 0, 'f', 3)
                .arg(1e3 * o.driftRms.y() / g, 0, 'f', 3)
                .arg(1e3 * o.driftRms.z() / g, 0, 'f', 3)
                .arg(1e3 * o.residualRms.x() / g, 0, 'f', 3)
                .arg(1e3 * o.residualRms.y() / g, 0, 'f', 3)
                .arg(1e3 * o.residualRms.z() / g, 0, 'f', 3);
    text += QStringLiteral("wrote %1\n").arg(p.value(QStringLiteral("output")));
    cli::out(text);
    return cli::Ok;
}

} // namespace

ACCELCAL_VERB(thermal_fit, "thermal-fit",
              "learn the drift with temperature from a soak and add it to coefficients", run);
