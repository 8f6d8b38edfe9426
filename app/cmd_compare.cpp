// accelcal compare: how a sensor's calibration B differs from an earlier one A, figure by figure
// (core/calib/calibration_change.h): B − A with the 1σ of the change and a verdict.
#include "adapters/usecase/calibration_history.h"
#include "app/cli.h"
#include "core/base/input_error.h"
#include "core/calib/calibration_change.h"

#include <QJsonDocument>

using namespace accelcal;

namespace {

const QString kVerb = QStringLiteral("compare");

int run(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        QStringLiteral("Compare two calibrations of one sensor: for every datasheet figure the "
                       "change B - A with its 1σ, z = |B - A| / σ and whether the part has "
                       "changed."));
    p.addPositionalArgument(QStringLiteral("A"), QStringLiteral("The earlier coefficients file."));
    p.addPositionalArgument(QStringLiteral("B"), QStringLiteral("The later coefficients file."));
    p.addOption(
        {QStringLiteral("json"), QStringLiteral("Print the comparison as JSON instead of text.")});
    int code = 0;
    if (!cli::parseArgs(p, kVerb, args, code))
        return code;
    const QStringList files = p.positionalArguments();
    if (files.size() != 2)
        return cli::fail(kVerb,
                         QStringLiteral("expected two coefficients files, A.json and B.json (see "
                                        "accelcal compare --help)"),
                         cli::BadInput);
    try {
        const CalibrationRecord a = readCalibrationRecord(files[0], files[0]);
        const CalibrationRecord b = readCalibrationRecord(files[1], files[1]);
        if (const std::string why = whyNotComparable(a, b); !why.empty())
            return cli::fail(kVerb, QStringLiteral("refused: ") + QString::fromStdString(why),
                             cli::BadInput);
        const CalibrationChange c = compareCalibrations(a, b);
        if (p.isSet(QStringLiteral("json")))
            cli::out(QString::fromUtf8(
                QJsonDocument(calibrationChangeJson(c, a, b)).toJson(QJsonDocument::Indented)));
        else
            cli::out(QStringLiteral("sensor %1 (%2)\n")
                         .arg(QString::fromStdString(a.sensorId), QString::fromStdString(a.units)) +
                     QString::fromStdString(formatCalibrationChange(c, a, b)));
        return cli::Ok;
    } catch (const InputError &e) {
        return cli::fail(kVerb, QString::fromStdString(e.what()), cli::BadInput);
    }
}

} // namespace

ACCELCAL_VERB(compare, "compare",
              "compare two calibrations of one sensor: what changed, against the 1σ of the change",
              run);
