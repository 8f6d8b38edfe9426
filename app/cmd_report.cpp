// accelcal report: the calibration certificate (PDF) of a session and its coefficients.
#include "app/cli.h"
#include "core/calib/estimator.h"
#include "core/formats/coefficients_json.h"
#include "core/formats/session_json.h"
#include "core/io/input_error.h"
#include "ui/i18n/language.h"
#include "ui/report/certificate.h"

#include <QDateTime>
#include <QFileInfo>

using namespace accelcal;

namespace {

const QString kVerb = QStringLiteral("report");

/// fitSession with the coefficients' model: Auto first (the choice `fit` makes by default),
/// then the file's kind explicitly if Auto chose another.
FitResult refit(const LoadedSession &s, const CoefficientsFile &c)
{
    FitOptions opt;
    FitResult f = fitSession(s.info, s.samples, opt);
    if (f.determined && f.model.kind == c.model.kind)
        return f;
    opt.model = c.model.kind == ModelKind::Linear ? ModelChoice::Linear : ModelChoice::Quadratic;
    return fitSession(s.info, s.samples, opt);
}

int run(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Write the calibration certificate (PDF) of a session and its coefficients."));
    p.addPositionalArgument(QStringLiteral("SESSION.json"), QStringLiteral("Session manifest."));
    p.addOptions({{QStringLiteral("coefficients"),
                   QStringLiteral("Coefficients to certify (accelcal-coefficients JSON)."),
                   QStringLiteral("C.json")},
                  {{QStringLiteral("o"), QStringLiteral("output")},
                   QStringLiteral("The PDF to write."),
                   QStringLiteral("report.pdf")},
                  {QStringLiteral("lang"),
                   QStringLiteral("Language of the certificate: %1 (default: ACCELCAL_LANG, the "
                                  "setting, or the system's).")
                       .arg(ui::availableLanguages().join(QStringLiteral(", "))),
                   QStringLiteral("CODE")}});
    int code = 0;
    if (!cli::parseArgs(p, kVerb, args, code))
        return code;
    if (p.positionalArguments().size() != 1)
        return cli::fail(kVerb, QStringLiteral("expected one SESSION.json (see --help)"),
                         cli::BadInput);
    if (!p.isSet(QStringLiteral("coefficients")))
        return cli::fail(kVerb, QStringLiteral("--coefficients C.json is required"), cli::BadInput);
    if (!p.isSet(QStringLiteral("output")))
        return cli::fail(kVerb, QStringLiteral("-o report.pdf is required"), cli::BadInput);
    if (p.isSet(QStringLiteral("lang")) && !ui::installLanguage(p.value(QStringLiteral("lang"))))
        return cli::fail(kVerb,
                         QStringLiteral("--lang '%1': no such translation (available: %2)")
                             .arg(p.value(QStringLiteral("lang")),
                                  ui::availableLanguages().join(QStringLiteral(", "))),
                         cli::BadInput);
    const QString manifest = p.positionalArguments().front();
    const QString coefficients = p.value(QStringLiteral("coefficients"));
    ui::CertificateInput in;
    LoadedSession session;
    try {
        session = loadSession(manifest);
        in.coefficients = readCoefficientsFile(coefficients);
    } catch (const InputError &e) {
        return cli::fail(kVerb, QString::fromStdString(e.what()), cli::BadInput);
    }
    if (!in.coefficients.sensorId.isEmpty() &&
        in.coefficients.sensorId.toStdString() != session.info.sensorId)
        return cli::fail(kVerb,
                         QStringLiteral("%1 is for sensor '%2' but the session is of '%3'")
                             .arg(coefficients, in.coefficients.sensorId,
                                  QString::fromStdString(session.info.sensorId)),
                         cli::BadInput);
    in.session = session.info;
    in.sessionFile = QFileInfo(manifest).fileName();
    in.coefficientsFile = QFileInfo(coefficients).fileName();
    in.refit = refit(session, in.coefficients);
    in.issuedUtc = QDateTime::currentDateTimeUtc();
    in.software = QStringLiteral("accelcal " ACCELCAL_VERSION);
    QString error;
    if (!ui::writeCertificatePdf(in, p.value(QStringLiteral("output")), error))
        return cli::fail(kVerb, error, cli::Failure);
    cli::out(QStringLiteral("wrote %1\n").arg(p.value(QStringLiteral("output"))));
    return cli::Ok;
}

} // namespace

ACCELCAL_GUI_VERB(report, "report", "write the calibration certificate (PDF) of a session", run);
