// accelcal export-c: a C header with the coefficients and a static inline function applying the
// model, for firmware (docs/physics.md §1 ordering of E12 and E2).
#include "accelcal_version.h"
#include "adapters/formats/coefficients_json.h"
#include "app/cli.h"
#include "core/base/input_error.h"
#include "core/firmware/c_header.h"

#include <QFileInfo>

using namespace accelcal;

namespace {

const QString kVerb = QStringLiteral("export-c");

bool allFinite(const SensorModel &m)
{
    return m.theta.allFinite();
}

int run(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        QStringLiteral("Write a C header with the coefficients and a function applying them."));
    p.addPositionalArgument(QStringLiteral("C.json"), QStringLiteral("Coefficients JSON."));
    p.addOptions(
        {{{QStringLiteral("o"), QStringLiteral("output")},
          QStringLiteral("Header to write (default: standard output)."),
          QStringLiteral("FILE.h")},
         {QStringLiteral("prefix"), QStringLiteral("Prefix of the C names (default accelcal)."),
          QStringLiteral("NAME")},
         {QStringLiteral("force"),
          QStringLiteral("Write a header even of coefficients exported with --force (not a valid "
                         "calibration): its first line then says so, and "
                         "<PREFIX>_CALIBRATION_NOT_VALID is 1.")}});
    int code = 0;
    if (!cli::parseArgs(p, kVerb, args, code))
        return code;
    if (!cli::checkArgs(p, kVerb, QStringLiteral("C.json"), {}, code))
        return code;
    CHeaderInfo info;
    if (p.isSet(QStringLiteral("prefix")))
        info.prefix = p.value(QStringLiteral("prefix")).toStdString();
    if (!isCPrefix(info.prefix))
        return cli::fail(kVerb,
                         QStringLiteral("--prefix '%1' is not a C identifier (a letter, then "
                                        "letters, digits or _, at most 40)")
                             .arg(QString::fromStdString(info.prefix)),
                         cli::BadInput);
    const QString input = p.positionalArguments().front();
    CoefficientsFile c;
    try {
        c = readCoefficientsFile(input);
    } catch (const InputError &e) {
        return cli::fail(kVerb, QString::fromStdString(e.what()), cli::BadInput);
    }
    if (!allFinite(c.model))
        return cli::fail(kVerb, input + QStringLiteral(": coefficients are not all finite"),
                         cli::BadInput);
    // Never put a wrong calibration into firmware (unless forced, and then the header says so).
    if (!cli::acceptCoefficients(kVerb, c, input, p.isSet(QStringLiteral("force")), code))
        return code;
    if (!c.forced.isEmpty())
        info.notValid = forcedBanner(c.forced).toStdString();
    info.sensorId = c.sensorId.toStdString();
    info.units = c.units.toStdString();
    info.createdUtc = c.createdUtc.toStdString();
    info.software = ACCELCAL_SOFTWARE;
    info.source = QFileInfo(input).fileName().toStdString();
    info.validRange = c.validRange();
    info.thermal = c.thermal;
    if (c.thermal)
        cli::err(QStringLiteral("note: %1 has a thermal model: %2_apply(e, temp_c, f) takes the "
                                "sensor temperature in °C\n")
                     .arg(QFileInfo(input).fileName(), QString::fromStdString(info.prefix)));
    const std::string text = cHeader(c.model, info);
    return cli::writeTextOutput(p, kVerb, text,
                                QStringLiteral("%1 model, prefix %2")
                                    .arg(QString::fromStdString(toString(c.model.kind)),
                                         QString::fromStdString(info.prefix)));
}

} // namespace

ACCELCAL_VERB(export_c, "export-c", "write a C header applying the coefficients, for firmware",
              run);
