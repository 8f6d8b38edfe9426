#include "ui/report/certificate.h"

#include "ui/report/change_text.h"
#include "ui/report/datasheet_table.h"
#include "ui/report/page_layout.h"
#include "ui/report/refusal_text.h"
#include "ui/report/result_table.h"
#include "ui/report/uncertainty_table.h"

#include "accelcal_version.h"
#include "adapters/formats/fit_coefficients.h"
#include "adapters/formats/json_util.h"
#include "adapters/formats/mlp_json.h"
#include "adapters/formats/session_json.h"
#include "adapters/formats/table_data.h"
#include "adapters/usecase/mlp_training.h"
#include "core/base/input_error.h"
#include "core/calib/joint.h"
#include "core/calib/thermal.h"
#include "core/usecase/trial_overlap.h"
#include "ui/i18n/diagnosis_text.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QFileInfo>
#include <QGuiApplication>
#include <QImage>
#include <QJsonValue>
#include <QLocale>
#include <QPainter>
#include <QPdfWriter>

#include <algorithm>
#include <cmath>
#include <limits>

namespace accelcal::ui {

namespace {

class Certificate
{
    Q_DECLARE_TR_FUNCTIONS(Certificate)
};

QString num(double v, int digits = 4)
{
    if (!std::isfinite(v))
        return QStringLiteral("—");
    return QLocale().toString(v, 'g', digits);
}

QString fixed(double v, int decimals)
{
    return std::isfinite(v) ? QLocale().toString(v, 'f', decimals) : QStringLiteral("—");
}

QString placementText(const Placement &p)
{
    if (!p.up.empty())
        return Certificate::tr("%1 up, %2 along the rail")
            .arg(QString::fromStdString(p.up), QString::fromStdString(p.along));
    // Rows of R are the rail's x (along) and z (up) in the fixture frame.
    auto vec = [](const Eigen::RowVector3d &v) {
        QStringList c;
        for (int k = 0; k < 3; ++k) // rounded first, so no "-0.00"
            c << fixed(std::round(v(k) * 100.0) / 100.0 + 0.0, 2);
        return QStringLiteral("(%1)").arg(c.join(QStringLiteral(", ")));
    };
    return Certificate::tr("up %1, along %2").arg(vec(p.R.row(2)), vec(p.R.row(0)));
}

const TrialFit *findFit(const FitResult &f, const std::string &id)
{
    for (const TrialFit &t : f.trials)
        if (t.id == id)
            return &t;
    return nullptr;
}

/// A date and time in UTC in the locale's digits: "2026-12-12 10:00:00 UTC". An ISO text that
/// does not parse is shown as it is.
QString utcText(const QDateTime &t)
{
    if (!t.isValid())
        return Certificate::tr("not recorded");
    return Certificate::tr("%1 UTC").arg(
        QLocale().toString(t.toUTC(), QStringLiteral("yyyy-MM-dd HH:mm:ss")));
}

QString utcText(const QString &iso)
{
    if (iso.isEmpty())
        return Certificate::tr("not recorded");
    const QDateTime t = QDateTime::fromString(iso, Qt::ISODate);
    return t.isValid() ? utcText(t) : iso;
}

/// A name given on the command line or the session page, or what stands in for it.
QString nameOrNotStated(const QString &name)
{
    return name.trimmed().isEmpty() ? Certificate::tr("not stated") : name.trimmed();
}

QString modelName(const CertificateInput &in)
{
    const QString variant = in.coefficients.fit.value(QStringLiteral("variant")).toString();
    // A word of the diagnoses' vocabulary ("linear", "quadratic (1 g sphere pinned)") in the
    // certificate's language; another name as it is.
    return diagnosisWord(variant.isEmpty() ? toString(in.coefficients.model.kind)
                                           : variant.toStdString());
}

/// The temperature of the calibration: the rests' when recorded, with the session's stated one.
QString temperatureText(const CertificateInput &in)
{
    QLocale loc;
    loc.setNumberOptions(loc.numberOptions() | QLocale::OmitGroupSeparator);
    const QString stated = loc.toString(in.session.temperatureC, 'f', 1);
    if (!in.restTemperature)
        return Certificate::tr("%1 °C as stated for the session (the sensor's temperature was "
                               "not recorded)")
            .arg(stated);
    return Certificate::tr("%1–%2 °C measured by the sensor over the rests used (mean %3 °C); "
                           "%4 °C stated for the session")
        .arg(loc.toString(in.restTemperature->minC, 'f', 1),
             loc.toString(in.restTemperature->maxC, 'f', 1),
             loc.toString(in.restTemperature->meanC, 'f', 1), stated);
}

/// The covariance the figures' uncertainties come from: the refit's when it fitted the file's
/// model (the file keeps only each coefficient's σ, not their correlations), else the file's σ
/// without correlations, else none. `note` says which when it is not the refit's.
std::optional<Mat30> figureCovariance(const CertificateInput &in, QString &note)
{
    const SensorModel &m = in.coefficients.model;
    if (in.refit.determined && in.refit.model.kind == m.kind)
        return figuresCovariance(in.refit);
    if (in.coefficients.sigma) {
        Mat30 cov = Mat30::Zero();
        const Theta &sd = *in.coefficients.sigma;
        for (int k = 0; k < 30; ++k)
            cov(k, k) = sd.data()[k] * sd.data()[k];
        note = Certificate::tr("The 1σ come from the coefficients file's σ without their "
                               "correlations (refitting the session did not give this model).");
        return cov;
    }
    note = Certificate::tr("No uncertainties: the coefficients file gives none.");
    return std::nullopt;
}

/// Page 1: the certificate itself. Who and what, when and in which conditions, the result with
/// its uncertainty, the statement of conformity with its rule, the change since the previous
/// calibration and who stands behind it.
void certificatePage(PageLayout &page, const CertificateInput &in)
{
    const SessionInfo &s = in.session;
    const bool valid = certificateRefusal(in).isEmpty();
    if (!valid) // the first line of the certificate, as of the coefficients file
        page.warning(certificateBanner(in));
    page.title(Certificate::tr("Accelerometer calibration certificate"));
    page.keyValues({{Certificate::tr("Certificate number"),
                     certificateNumber(QString::fromStdString(s.sensorId), in.issuedUtc)},
                    {Certificate::tr("Issued"), utcText(in.issuedUtc)}},
                   0.26);

    page.subheading(Certificate::tr("Item calibrated"));
    QLocale plain; // as the result table prints the nominal scale: 16384, not 16,384
    plain.setNumberOptions(plain.numberOptions() | QLocale::OmitGroupSeparator);
    const QString part = QString::fromStdString(s.part);
    page.keyValues({{Certificate::tr("Sensor"), QString::fromStdString(s.sensorId)},
                    {Certificate::tr("Part"), part.isEmpty() ? Certificate::tr("not given") : part},
                    {Certificate::tr("Raw output units"), QString::fromStdString(s.units)},
                    {Certificate::tr("Nominal scale"),
                     s.nominalScale > 0 ? Certificate::tr("%1 %2 per g")
                                              .arg(plain.toString(s.nominalScale, 'g', 6),
                                                   QString::fromStdString(s.units))
                                        : Certificate::tr("not given")}},
                   0.26);

    page.subheading(Certificate::tr("Calibration"));
    const FitResult &f = in.refit;
    page.keyValues(
        {{Certificate::tr("Laboratory"), nameOrNotStated(in.laboratory)},
         {Certificate::tr("Calibrated"), utcText(in.coefficients.createdUtc)},
         {Certificate::tr("Method"),
          Certificate::tr("%1 fit of the %2 model to %3 of %4 trials in a fixture (see Method)")
              .arg(in.coefficients.fit.value(QStringLiteral("method"))
                       .toString(QStringLiteral("slide+static")),
                   modelName(in), QLocale().toString(f.usedTrials),
                   QLocale().toString(static_cast<qlonglong>(s.trials.size())))},
         {Certificate::tr("Local gravity"), Certificate::tr("%1 m/s²").arg(num(s.gravity, 7))},
         {Certificate::tr("Temperature"), temperatureText(in)}},
        0.26);

    // The result ± U with the statement of conformity.
    QString covNote;
    const std::optional<Mat30> cov = figureCovariance(in, covNote);
    const DatasheetFigures figures =
        datasheetFigures(in.coefficients.model, cov ? *cov : Mat30::Zero(), s);
    ResultOptions options;
    options.coverageFactor = in.uncertainty.valid ? in.uncertainty.coverageFactor : 2.0;
    options.withUncertainty = cov.has_value();
    options.validCalibration = valid;
    const ResultTable result = resultTable(figures, options, QLocale());
    page.subheading(Certificate::tr("Result (k = %1)").arg(num(options.coverageFactor, 3)));
    page.note(result.caption);
    if (!result.rows.empty())
        page.table(result.header, result.rows, {2.2, 1.4, 1.4, 1.4, 1.35, 1.25},
                   TableStyle::KeepTogether);
    for (const QString &n : result.notes)
        page.note(n);

    const UncertaintyTable u = uncertaintyTable(in.uncertainty, in.restTemperature, QLocale());
    page.subheading(Certificate::tr("Expanded uncertainty of the calibrated output"));
    if (u.valid) {
        page.note(Certificate::tr("Per fixture axis, of the calibrated specific force at 1 g, "
                                  "worst and RMS over %1 orientations, in mg; it covers the "
                                  "calibration, not the noise of a single reading (budget: "
                                  "Expanded uncertainty and its budget).")
                      .arg(QLocale().toString(in.uncertainty.directions)));
        page.table({Certificate::tr("Quantity (mg)"), u.header[1], u.header[2], u.header[3]},
                   {u.rows[0], u.rows[1]}, {3.4, 1.0, 1.0, 1.0}, TableStyle::KeepTogether);
    } else {
        page.note(u.caption);
    }

    page.subheading(Certificate::tr("Statement of conformity"));
    page.statement(result.statement);
    if (!result.rule.isEmpty())
        page.note(result.rule);

    page.subheading(Certificate::tr("Change since the previous calibration"));
    page.note(previousCalibrationText(in.previous, QString::fromStdString(s.sensorId)).brief);

    const QString signHere = Certificate::tr("Name, signature and date");
    page.signatures({{Certificate::tr("Performed by"), in.operatorName.trimmed(), signHere},
                     {Certificate::tr("Approved by"), in.approverName.trimmed(), signHere}});
}

void method(PageLayout &page, const CertificateInput &in)
{
    const FitResult &f = in.refit;
    const CoefficientsFile &c = in.coefficients;
    page.heading(Certificate::tr("Method"));
    page.paragraph(Certificate::tr(
        "The sensor was mounted in a fixture and calibrated against gravity and a measured "
        "displacement. In each static trial it rests in a known placement and senses gravity; "
        "in each slide it is moved along a rail between two rests over a distance measured "
        "with a caliper, which fixes its scale along the rail. One model of the sensor, "
        "f = T·E + A·E12 + S·E2 + b (E the raw output, E12 = [ExEy, EyEz, EzEx], "
        "E2 = [Ex², Ey², Ez²], f the specific force in m/s² in the fixture's frame), is fitted "
        "to all trials by weighted least squares. The figures of page 1 are computed from that "
        "model; their standard uncertainties are propagated from the covariance of its "
        "parameters, and U = k·u. The trials, the coefficients and their residuals are in "
        "Annex A."));
    page.keyValues({
        {Certificate::tr("Model"), modelName(in)},
        {Certificate::tr("Fit"), c.fit.value(QStringLiteral("method")).toString().isEmpty()
                                     ? Certificate::tr("not recorded")
                                     : c.fit.value(QStringLiteral("method")).toString()},
        {Certificate::tr("Trials used"),
         Certificate::tr("%1 of %2")
             .arg(QLocale().toString(f.usedTrials))
             .arg(QLocale().toString(static_cast<qlonglong>(in.session.trials.size())))},
        {Certificate::tr("Static residual (RMS)"),
         Certificate::tr("%1 m/s²").arg(num(f.rmsStaticMps2, 3))},
        {Certificate::tr("Displacement residual (RMS)"),
         Certificate::tr("%1 mm").arg(num(f.rmsDisplacementMm, 3))},
        {Certificate::tr("χ²/dof"),
         f.dof > 0 ? Certificate::tr("%1 (%2 degrees of freedom)")
                         .arg(fixed(f.chi2 / f.dof, 2), QLocale().toString(f.dof))
                   : QStringLiteral("—")},
        {Certificate::tr("Fixture precision"),
         Certificate::tr("%1° (%2)")
             .arg(num(f.fixturePrecisionDeg, 2), f.fixturePrecisionEstimated
                                                     ? Certificate::tr("estimated from the data")
                                                     : Certificate::tr("given"))},
        {Certificate::tr("Software"),
         c.software == in.software || c.software.isEmpty()
             ? in.software
             : Certificate::tr("%1 (coefficients made by %2)").arg(in.software, c.software)},
        {Certificate::tr("Session"), in.sessionFile},
        {Certificate::tr("Coefficients"), in.coefficientsFile},
    });
    const double dev = refitDeviationSigma(in);
    if (!f.determined)
        page.paragraph(Certificate::tr("Note: refitting this session does not determine the "
                                       "model (%1); the residuals in Annex A are of that attempt.")
                           .arg(diagnosisText(f.refusal)));
    else if (dev > 0.01)
        page.paragraph(Certificate::tr("Note: the coefficients differ from a refit of this "
                                       "session by up to %1σ (they were made with other options "
                                       "or data); the residuals in Annex A are of the refit.")
                           .arg(num(dev, 2)));
}

void trials(PageLayout &page, const CertificateInput &in)
{
    page.heading(Certificate::tr("A.3 Trials"));
    std::vector<QStringList> rows;
    for (const Trial &t : in.session.trials) {
        const TrialFit *f = findFit(in.refit, t.id);
        const bool slide = t.kind == TrialKind::Slide;
        QString status = Certificate::tr("not fitted");
        QString staticRes = QStringLiteral("—"), dispRes = QStringLiteral("—"),
                norm = QStringLiteral("—");
        if (f && f->used) {
            status = f->flagged ? Certificate::tr("flagged: over %1σ").arg(num(in.flagThreshold, 2))
                                : Certificate::tr("used");
            staticRes = num(f->staticResidual.norm(), 3);
            if (slide)
                dispRes = fixed(f->displacementResidualMm.x(), 3);
            norm = fixed(f->normalisedResidual, 2);
        } else if (f) {
            status = Certificate::tr("rejected: %1").arg(diagnosisText(f->rejectReason));
        }
        rows.push_back({QString::fromStdString(t.id),
                        slide ? Certificate::tr("slide") : Certificate::tr("static"),
                        placementText(t.placement),
                        Certificate::tr("%1 – %2").arg(fixed(t.tBegin, 2), fixed(t.tEnd, 2)),
                        slide ? fixed(t.distanceMm, 2) : QStringLiteral("—"), staticRes, dispRes,
                        norm, status});
    }
    page.table({Certificate::tr("Trial"), Certificate::tr("Kind"), Certificate::tr("Placement"),
                Certificate::tr("Window (s)"), Certificate::tr("Caliper (mm)"),
                Certificate::tr("Static |r| (m/s²)"), Certificate::tr("Displ. r (mm)"),
                Certificate::tr("Norm. r"), Certificate::tr("Status")},
               rows, {0.7, 0.7, 4.2, 1.6, 1.0, 1.1, 1.1, 0.8, 1.6}, TableStyle::Dense);
    auto chart = trialResidualChart(trialResidualBars(in.refit), in.flagThreshold);
    page.block(70.0, [&](QPainter &p, const QRectF &r) {
        renderChart(*chart, p, r, QSizeF(r.width() / r.height() * 280.0, 280.0));
    });
}

QString plusMinus(double v, const std::optional<Theta> &sigma, int row, int col)
{
    if (!sigma)
        return num(v, 6);
    return Certificate::tr("%1 ± %2").arg(num(v, 6), num((*sigma)(row, col), 2));
}

void coefficientBlock(PageLayout &page, const CertificateInput &in, const QString &caption,
                      int firstCol, const QStringList &columns)
{
    const SensorModel &m = in.coefficients.model;
    page.need(30.0);
    page.paragraph(caption);
    std::vector<QStringList> rows;
    const char *const outputs[3] = {"fx", "fy", "fz"};
    for (int r = 0; r < 3; ++r) {
        QStringList row{QLatin1String(outputs[r])};
        for (int c = 0; c < columns.size(); ++c)
            row << plusMinus(m.theta(r, firstCol + c), in.coefficients.sigma, r, firstCol + c);
        rows.push_back(row);
    }
    QStringList header{Certificate::tr("Output")};
    header << columns;
    std::vector<double> widths{0.7};
    widths.resize(static_cast<std::size_t>(columns.size()) + 1, 2.0);
    page.table(header, rows, widths);
}

void coefficients(PageLayout &page, const CertificateInput &in)
{
    page.heading(Certificate::tr("A.1 Coefficients (raw units → m/s², fixture frame), ± 1σ"));
    page.paragraph(
        Certificate::tr("Condition number of the fit: %1.").arg(num(in.refit.condition, 3)));
    if (!in.coefficients.sigma)
        page.paragraph(Certificate::tr("The coefficients file gives no uncertainties."));
    coefficientBlock(page, in, Certificate::tr("T: scale and misalignment (m/s² per unit)"),
                     theta_cols::T,
                     {QStringLiteral("Ex"), QStringLiteral("Ey"), QStringLiteral("Ez")});
    if (in.coefficients.model.kind == ModelKind::Quadratic) {
        coefficientBlock(page, in, Certificate::tr("A: cross-product terms (m/s² per unit²)"),
                         theta_cols::A,
                         {QStringLiteral("ExEy"), QStringLiteral("EyEz"), QStringLiteral("EzEx")});
        coefficientBlock(page, in, Certificate::tr("S: quadratic terms (m/s² per unit²)"),
                         theta_cols::S,
                         {QStringLiteral("Ex²"), QStringLiteral("Ey²"), QStringLiteral("Ez²")});
    } else {
        page.paragraph(Certificate::tr("Linear model: A and S are zero."));
    }
    coefficientBlock(page, in, Certificate::tr("b: bias (m/s²)"), theta_cols::b,
                     {Certificate::tr("bias")});
}

void datasheet(PageLayout &page, const CertificateInput &in)
{
    QString covNote;
    const std::optional<Mat30> cov = figureCovariance(in, covNote);
    const DatasheetTable t = datasheetTable(
        datasheetFigures(in.coefficients.model, cov ? *cov : Mat30::Zero(), in.session), QLocale());
    page.need(60.0);
    page.heading(Certificate::tr("A.2 Datasheet figures, ± 1σ"));
    page.paragraph(t.caption);
    if (!t.rows.empty())
        page.table(t.header, t.rows, {2.6, 1.6, 1.6, 1.6, 1.3}, TableStyle::KeepTogether);
    if (!t.nonOrthogonality.isEmpty())
        page.paragraph(t.nonOrthogonality);
    if (!covNote.isEmpty())
        page.paragraph(covNote);
    for (const QString &n : t.notes) {
        if (t.anyOutside)
            page.warning(n);
        else
            page.paragraph(n);
    }
}

void uncertaintySection(PageLayout &page, const CertificateInput &in)
{
    const UncertaintyTable t = uncertaintyTable(in.uncertainty, in.restTemperature, QLocale());
    page.need(60.0);
    page.heading(Certificate::tr("Expanded uncertainty and its budget"));
    page.paragraph(t.caption);
    if (!t.notValid.isEmpty())
        page.warning(t.notValid);
    if (t.valid) {
        std::vector<QStringList> rows = t.rows;
        rows.insert(rows.end(), t.readingRows.begin(), t.readingRows.end());
        page.table(t.header, rows, {3.4, 1.0, 1.0, 1.0}, TableStyle::KeepTogether);
        page.paragraph(t.sampleNoise);
    }
    page.paragraph(t.temperature);
}

/// Each figure against the previous calibration, when there is one to compare with (page 1
/// has the counts).
void previousCalibration(PageLayout &page, const CertificateInput &in)
{
    const ChangeText t = previousCalibrationText(in.previous, in.coefficients.sensorId);
    if (t.lines.isEmpty())
        return;
    page.heading(Certificate::tr("Change since the previous calibration"));
    page.paragraph(t.headline);
    page.paragraph(t.lines.join(QLatin1Char('\n')));
    for (const QString &s : {t.worstU, t.counts})
        if (!s.isEmpty())
            page.paragraph(s);
}

/// "°C", "°C²", "°C³": the unit of a coefficient of ΔTᵏ.
QString perDegree(int k)
{
    static const char *const powers[3] = {"", "²", "³"};
    return QStringLiteral("°C") + QString::fromUtf8(powers[std::clamp(k, 1, 3) - 1]);
}

/// value ± σ (k = 1), both to the σ's second significant digit.
QString thermalCell(double value, double sigma)
{
    if (!(sigma > 0.0) || !std::isfinite(sigma))
        return num(value, 3);
    const int decimals = std::clamp(1 - static_cast<int>(std::floor(std::log10(sigma))), 0, 6);
    return Certificate::tr("%1 ± %2").arg(fixed(value, decimals), fixed(sigma, decimals));
}

QString celsius(double c)
{
    QLocale loc;
    loc.setNumberOptions(loc.numberOptions() | QLocale::OmitGroupSeparator);
    return loc.toString(c, 'f', 1);
}

void temperatureRange(PageLayout &page, const CertificateInput &in)
{
    const CoefficientsFile &c = in.coefficients;
    page.need(40.0);
    page.heading(Certificate::tr("Temperature range"));
    if (!c.thermal) {
        // The file's rests when it records them, else the refit's.
        const std::optional<TemperatureSpan> rests =
            c.temperatureRecorded ? c.temperature : in.restTemperature;
        page.paragraph(
            rests ? Certificate::tr("Range covered: %1–%2 °C, the temperature of the rests used. "
                                    "The coefficients file has no thermal compensation.")
                        .arg(celsius(rests->minC), celsius(rests->maxC))
                  : Certificate::tr("Range covered: not known (temperature not recorded). The "
                                    "coefficients file has no thermal compensation."));
        return;
    }
    const ThermalModel &m = *c.thermal;
    page.paragraph(
        Certificate::tr("Range covered: %1–%2 °C, with the thermal compensation of the "
                        "coefficients file (order %3, reference temperature %4 °C): "
                        "f = (f_ref − d(ΔT)) / (1 + s(ΔT)), ΔT = clamp(T, %1 °C, %2 °C) − %4 °C, "
                        "d and s polynomials in ΔT without a constant term. Outside the range it "
                        "was fitted over, the compensation is clamped to its ends. Coefficients "
                        "per output axis (fixture frame), ± 1σ (k = 1); mg = 10⁻³ g.")
            .arg(celsius(m.minC), celsius(m.maxC), QLocale().toString(m.order()), celsius(m.refC)));
    const double mg = 1e-3 * in.session.gravity;
    std::vector<QStringList> rows;
    for (int k = 1; k <= m.order(); ++k) {
        QStringList row{
            Certificate::tr("Zero-g drift d%1 (mg/%2)").arg(QLocale().toString(k), perDegree(k))};
        for (int r = 0; r < 3; ++r)
            row << thermalCell(m.offset(r, k - 1) / mg, m.offsetSigma(r, k - 1) / mg);
        rows.push_back(row);
    }
    if (m.hasSensitivity())
        for (int k = 1; k <= m.order(); ++k) {
            QStringList row{Certificate::tr("Sensitivity drift s%1 (ppm/%2)")
                                .arg(QLocale().toString(k), perDegree(k))};
            for (int r = 0; r < 3; ++r)
                row << thermalCell(1e6 * m.sensitivity(r, k - 1),
                                   1e6 * m.sensitivitySigma(r, k - 1));
            rows.push_back(row);
        }
    page.table({Certificate::tr("Coefficient (± 1σ)"), QStringLiteral("x"), QStringLiteral("y"),
                QStringLiteral("z")},
               rows, {2.2, 1.3, 1.3, 1.3});
}

void undetermined(PageLayout &page, const CertificateInput &in)
{
    page.heading(Certificate::tr("What the trials do not determine"));
    if (in.refit.undetermined.empty()) {
        page.paragraph(Certificate::tr("These trials determine every parameter of the model "
                                       "that was fitted."));
    } else {
        std::vector<QStringList> rows;
        for (const Undetermined &u : in.refit.undetermined)
            rows.push_back({diagnosisText(u.what), diagnosisText(u.why), diagnosisText(u.advice)});
        page.table(
            {Certificate::tr("Parameters"), Certificate::tr("Why"), Certificate::tr("What to add")},
            rows, {1.2, 2.0, 2.0});
    }
}

/// The fit's notes on how it chose the parameters it determines: for the specialist, after the
/// trials (a threshold of that choice read as an error of the output would mislead).
void modelSelection(PageLayout &page, const CertificateInput &in)
{
    if (in.refit.notes.empty())
        return;
    page.heading(Certificate::tr("A.4 Notes of the model selection"));
    page.paragraph(Certificate::tr("How the fit chose the parameters it determines. A model error "
                                   "named here is a threshold of that choice, not an error of the "
                                   "calibrated output: that is U, on page 1."));
    for (const Diagnosis &n : in.refit.notes)
        page.paragraph(Certificate::tr("Note: %1").arg(diagnosisText(n)));
}

void noiseFloorTable(PageLayout &page, const CertificateVerification &v)
{
    if (!v.noise) {
        if (!v.noiseProblem.isEmpty())
            page.paragraph(Certificate::tr("No noise floor: %1").arg(v.noiseProblem));
        return;
    }
    const RawNoise &n = *v.noise;
    const QString where =
        n.origin == NoiseOrigin::Model
            ? Certificate::tr("a noise model")
            : (n.origin == NoiseOrigin::TableHolds
                   ? Certificate::tr("%1 table tilt holds (%2 samples)")
                   : Certificate::tr("%1 static trials (%2 samples)"))
                  .arg(QLocale().toString(n.windows), QLocale().toString(n.samples));
    const Vec3 s = n.sigma();
    page.need(45.0); // the paragraph with the start of its table
    page.paragraph(
        Certificate::tr("Noise floor: the MSE that the sensor's noise alone gives, F = mean over "
                        "the run of diag(J·Σ·Jᵀ), J = ∂f/∂E (≈ T·diag(σ²)·Tᵀ), Σ the raw "
                        "per-sample noise measured on %1 (σ = %2, %3, %4 raw units). MSE − F "
                        "(± 1σ) is the calibration error with the noise removed; it may be "
                        "negative within the noise.")
            .arg(where, num(s(0), 3), num(s(1), 3), num(s(2), 3)));
    std::vector<QStringList> rows;
    for (const VerificationRow &r : v.rows) {
        if (!r.floor)
            continue;
        QStringList row{r.comparison};
        for (int k = 0; k < 3; ++k)
            row << num(r.floor->floor(k), 3);
        for (int k = 0; k < 3; ++k)
            row << Certificate::tr("%1 ± %2").arg(num(r.floor->excess(k), 2),
                                                  num(r.floor->excessSigma(k), 1));
        rows.push_back(row);
    }
    page.table({Certificate::tr("Comparison"), Certificate::tr("Floor x (m/s²)²"),
                Certificate::tr("Floor y (m/s²)²"), Certificate::tr("Floor z (m/s²)²"),
                Certificate::tr("MSE − floor x"), Certificate::tr("MSE − floor y"),
                Certificate::tr("MSE − floor z")},
               rows, {1.9, 0.9, 0.9, 0.9, 1.5, 1.5, 1.5}); // "± σ" cells are the widest
}

void verification(PageLayout &page, const CertificateInput &in)
{
    page.heading(Certificate::tr("Verification against the table"));
    if (!in.verification) {
        page.paragraph(Certificate::tr("The session has no verification run; this certificate "
                                       "contains no comparison with a table."));
        return;
    }
    const CertificateVerification &v = *in.verification;
    page.paragraph(
        Certificate::tr("Reference %1: %2 samples from %3 s to %4 s.")
            .arg(v.reference, QLocale().toString(v.samples), fixed(v.tBegin, 2), fixed(v.tEnd, 2)) +
        (in.nnFile.isEmpty() ? QString() : Certificate::tr(" MLP model: %1.").arg(in.nnFile)));
    std::vector<QStringList> errors, correlations;
    for (const VerificationRow &r : v.rows) {
        QStringList e{r.comparison}, c{r.comparison};
        for (int k = 0; k < 3; ++k)
            e << num(r.mse(k), 3);
        for (int k = 0; k < 3; ++k)
            e << num(r.rms(k), 3);
        for (int k = 0; k < 3; ++k) // R is close to 1: six decimals tell comparisons apart
            c << fixed(r.r(k), 6);
        c << fixed(r.rOverall, 6);
        errors.push_back(e);
        correlations.push_back(c);
    }
    page.table({Certificate::tr("Comparison"), Certificate::tr("MSE x (m/s²)²"),
                Certificate::tr("MSE y (m/s²)²"), Certificate::tr("MSE z (m/s²)²"),
                Certificate::tr("RMS x (m/s²)"), Certificate::tr("RMS y (m/s²)"),
                Certificate::tr("RMS z (m/s²)")},
               errors, {2.2, 1, 1, 1, 1, 1, 1});
    noiseFloorTable(page, v);
    if (const ModelRecommendation &rec = v.recommendation; rec.available) {
        const QString what = rec.aboveFloor ? Certificate::tr("error above the noise floor")
                                            : Certificate::tr("mean squared error");
        // The MLP only with its stated uncertainty (noise_floor.h), beside the slide
        // calibration's U at 1 g (docs/physics.md §3, "The MLP's uncertainty").
        const auto three = [](double a, double b, double c) {
            return Certificate::tr("%1, %2, %3").arg(num(a, 2), num(b, 2), num(c, 2));
        };
        QString text;
        if (rec.mlp) {
            const nn::OutputUncertainty &u = *rec.mlpUncertainty;
            const std::array<AxisUncertainty, 3> &slideU = in.uncertainty.oneG.axis;
            text = Certificate::tr("Recommended model: the MLP. Its %1 is at or below the slide "
                                   "calibration's on every axis of the verification run.")
                       .arg(what) +
                   (rec.mlpResidual ? Certificate::tr(" It is a residual network: it corrects "
                                                      "the 30-parameter calibration it was "
                                                      "trained on.")
                                    : QString()) +
                   (u.noiseRemoved
                        ? Certificate::tr(" Its expanded uncertainty (k = %1) is %2 m/s² on x, "
                                          "y, z, from %3 held-out table pairs with their noise "
                                          "removed.")
                        : Certificate::tr(" Its expanded uncertainty (k = %1) is at most %2 m/s² "
                                          "on x, y, z, from %3 held-out table pairs with their "
                                          "noise in it."))
                       .arg(num(u.coverageFactor, 3),
                            three(u.expanded(0), u.expanded(1), u.expanded(2)),
                            QLocale().toString(u.pairs)) +
                   (in.uncertainty.valid
                        ? Certificate::tr(" The slide calibration's is %1 m/s² (worst at 1 g).")
                              .arg(three(slideU[0].worstMps2, slideU[1].worstMps2,
                                         slideU[2].worstMps2))
                        : QString());
        } else if (rec.mlpLowerAxes == 3) {
            text = Certificate::tr("Recommended model: the slide calibration (30 parameters). The "
                                   "MLP's %1 is at or below it on every axis, but the MLP states "
                                   "no uncertainty (its file is from before AccelCal stated "
                                   "one); it is shown for comparison and is not recommended.")
                       .arg(what);
        } else {
            text = Certificate::tr("Recommended model: the slide calibration (30 parameters). The "
                                   "MLP's %1 is at or below it on %2 of 3 axes only; the MLP is "
                                   "shown for comparison and is not recommended.")
                       .arg(what)
                       .arg(QLocale().toString(rec.mlpLowerAxes));
        }
        page.paragraph(text);
    }
    page.table({Certificate::tr("Comparison"), Certificate::tr("R x"), Certificate::tr("R y"),
                Certificate::tr("R z"), Certificate::tr("R all")},
               correlations, {2.2, 1, 1, 1, 1});
    for (int axis = 0; axis < 3; ++axis) {
        auto chart = verificationOverlayChart(axis, v.t, v.axes[static_cast<std::size_t>(axis)]);
        page.block(62.0, [&](QPainter &p, const QRectF &r) {
            renderChart(*chart, p, r, QSizeF(r.width() / r.height() * 250.0, 250.0));
        });
    }
}

} // namespace

namespace {

VerificationRow verificationRow(const TableComparison &c)
{
    const QString name =
        c.id == "slide_vs_reference"
            ? Certificate::tr("slide calibration vs table")
            : (c.id == "mlp_vs_reference" ? Certificate::tr("MLP vs table")
                                          : Certificate::tr("slide calibration vs MLP"));
    const ComparisonMetrics &m = c.metrics;
    return {name, m.mse, m.rms, m.r, m.rOverall, c.floor};
}

/// The paper's Table 1 on the session's verification run (as `accelcal verify`), with the
/// curves for the overlay charts. Throws InputError.
CertificateVerification verificationOf(const LoadedSession &session, const QString &sessionPath,
                                       const SensorModel &model, const nn::Mlp *net)
{
    const PairedSeries ver = loadVerificationPairs(session, sessionPath.toStdString());
    ForceSeries slide;
    applyModel(model, ver.raw, slide);
    std::optional<ForceSeries> mlp;
    if (net)
        mlp = net->predict(ver.raw.transpose()).transpose();
    CertificateVerification v;
    v.reference = QString::fromStdString(session.info.verification->reference);
    v.samples = static_cast<long long>(ver.size());
    v.tBegin = ver.t.front();
    v.tEnd = ver.t.back();
    v.t = ver.t;
    try { // the comparison stands without it; the certificate says why it is missing
        v.noise = measureSessionNoise(session, sessionPath.toStdString());
    } catch (const InputError &e) {
        v.noiseProblem = QString::fromStdString(e.what());
    }
    const std::vector<TableComparison> rows =
        verifyAgainstTable(ver, &model, net, v.noise ? &*v.noise : nullptr);
    for (const TableComparison &c : rows)
        v.rows.push_back(verificationRow(c));
    v.recommendation = recommendModel(rows);
    auto column = [](const ForceSeries &s, int k) {
        return std::vector<double>(s.col(k).data(), s.col(k).data() + s.rows());
    };
    for (int k = 0; k < 3; ++k) {
        auto &curves = v.axes[static_cast<std::size_t>(k)];
        curves.push_back({Certificate::tr("table reference"), column(ver.reference, k)});
        curves.push_back({Certificate::tr("slide calibration"), column(slide, k)});
        if (mlp)
            curves.push_back({Certificate::tr("MLP"), column(*mlp, k)});
    }
    return v;
}

} // namespace

CertificateInput loadCertificateInput(const QString &sessionPath, const QString &coefficientsPath,
                                      const QString &nnPath, bool allowOverlap)
{
    if (nnPath.isEmpty())
        return loadCertificateInput(sessionPath, coefficientsPath, nullptr, {}, allowOverlap);
    const MlpFile f = readMlpFile(nnPath);
    checkCalibrationNetwork(f.net, nnPath.toStdString());
    return loadCertificateInput(sessionPath, coefficientsPath, &f.net, QFileInfo(nnPath).fileName(),
                                allowOverlap);
}

namespace {

/// loadCertificateInput() of coefficients read (or in memory) named `coefficientsPath`.
CertificateInput loadWith(const QString &sessionPath, const CoefficientsFile &coefficients,
                          const QString &coefficientsPath, const nn::Mlp *net,
                          const QString &nnName, bool allowOverlap)
{
    CertificateInput in;
    const LoadedSession session = loadSession(sessionPath);
    in.overlapWarnings =
        checkTrialOverlaps(session.info, session.samples, sessionPath.toStdString(), allowOverlap);
    in.coefficients = coefficients;
    if (net)
        checkCalibrationNetwork(*net, nnName.toStdString());
    if (session.info.verification) {
        in.verification = verificationOf(session, sessionPath, in.coefficients.model, net);
        in.nnFile = net ? nnName : QString();
    } else if (net) {
        throw InputError(sessionPath.toStdString(),
                         "verification: the session has no verification run to compare the MLP "
                         "on (--nn needs one)");
    }
    const std::string id = in.coefficients.sensorId.toStdString();
    if (!id.empty() && id != session.info.sensorId)
        throw InputError(coefficientsPath.toStdString(),
                         "sensor.id: these coefficients are for sensor '" + id +
                             "' but the session is of '" + session.info.sensorId + "'");
    in.session = session.info;
    in.laboratory = QString::fromStdString(session.info.laboratory);
    in.operatorName = QString::fromStdString(session.info.operatorName);
    in.sessionFile = QFileInfo(sessionPath).fileName();
    in.coefficientsFile = QFileInfo(coefficientsPath).fileName();
    // The trial list and residuals come from refitting the session the way the coefficients
    // were fitted: in joint mode with their stated prior (fit.method "joint"), else plainly.
    const auto refit = [&](const FitOptions &opt) {
        const QJsonObject &fit = in.coefficients.fit;
        const double prior = fit.value(QStringLiteral("fixture_prior_deg")).toDouble(0.0);
        if (fit.value(QStringLiteral("method")).toString() != QLatin1String("joint") ||
            !(prior > 0.0))
            return fitSession(session.info, session.samples, opt);
        JointOptions jo;
        jo.fit = opt;
        jo.fixturePrecisionDeg = prior;
        jo.sensitivity = false;
        return fitJoint(session.info, session.samples, {}, jo).fit;
    };
    // With the options the coefficients were fitted with (fit.options, fit.noise_model): a fit
    // made with --caliper-resolution, --fixture-precision or --noise is judged as it was made.
    FitOptions opt = fitOptionsFromJson(in.coefficients.fit, coefficientsPath.toStdString());
    in.refit = refit(opt);
    if (!in.refit.determined || in.refit.model.kind != in.coefficients.model.kind) {
        opt.model = in.coefficients.model.kind == ModelKind::Linear ? ModelChoice::Linear
                                                                    : ModelChoice::Quadratic;
        in.refit = refit(opt);
    }
    in.uncertainty = expandedUncertainty(in.refit, session.samples);
    in.restTemperature = fitTemperatureSpan(in.refit, session.samples);
    in.previous = compareWithPrevious(in.coefficients);
    in.flagThreshold = opt.flagThreshold;
    in.issuedUtc = QDateTime::currentDateTimeUtc();
    in.software = QStringLiteral(ACCELCAL_SOFTWARE);
    return in;
}

} // namespace

CertificateInput loadCertificateInput(const QString &sessionPath, const QString &coefficientsPath,
                                      const nn::Mlp *net, const QString &nnName, bool allowOverlap)
{
    return loadWith(sessionPath, readCoefficientsFile(coefficientsPath), coefficientsPath, net,
                    nnName, allowOverlap);
}

CertificateInput loadCertificateInput(const QString &sessionPath,
                                      const CoefficientsFile &coefficients,
                                      const QString &coefficientsName)
{
    return loadWith(sessionPath, coefficients, coefficientsName, nullptr, {}, false);
}

double refitDeviationSigma(const CertificateInput &in)
{
    if (!in.refit.determined)
        return std::numeric_limits<double>::infinity();
    const Theta &sigma = in.coefficients.sigma ? *in.coefficients.sigma : in.refit.sigma;
    const Theta diff = in.coefficients.model.theta - in.refit.model.theta;
    double worst = 0.0;
    for (int c = 0; c < 10; ++c)
        for (int r = 0; r < 3; ++r) {
            if (diff(r, c) == 0.0)
                continue;
            worst = std::max(worst, sigma(r, c) > 0.0 ? std::abs(diff(r, c)) / sigma(r, c)
                                                      : std::numeric_limits<double>::infinity());
        }
    return worst;
}

QString certificateRefusal(const CertificateInput &in)
{
    if (!in.coefficients.forced.isEmpty())
        return Certificate::tr("%1 was exported with --force although it is not a valid "
                               "calibration: %2")
            .arg(in.coefficientsFile, in.coefficients.forced);
    if (!in.refit.exportable())
        return Certificate::tr("refitting %1 with the model of %2 gives no valid calibration: %3")
            .arg(in.sessionFile, in.coefficientsFile, notExportableReasons(in.refit));
    return {};
}

QString certificateBanner(const CertificateInput &in)
{
    if (!in.coefficients.forced.isEmpty()) // the coefficients file's own first line
        return forcedBanner(in.coefficients.forced);
    const QString refusal = certificateRefusal(in);
    return refusal.isEmpty() ? QString() : forcedBanner(refusal);
}

QString certificateNumber(const QString &sensorId, const QDateTime &issuedUtc)
{
    // The calibration store's folder name of the id: only A–Z, a–z, 0–9, '.', '_', '-', and a
    // hash of the id when it had others, so that two ids never give the same number.
    return QStringLiteral("%1-%2").arg(
        sensorFolderName(sensorId),
        issuedUtc.toUTC().toString(QStringLiteral("yyyyMMdd'T'HHmmss'Z'")));
}

namespace {

/// The page at the device's resolution: A4 with the certificate's margins (mm).
const QMarginsF kPageMarginsMm(15, 15, 15, 12);

/// Lays the certificate out: page 1 alone (`firstPageOnly`), or all of it. `pages` is the total
/// for the footers (0: not known yet). Returns the number of pages laid out.
int layCertificate(QPainter &painter, const QSizeF &printablePx, double dpi,
                   const std::function<bool()> &newPage, const CertificateInput &in, int pages,
                   bool firstPageOnly)
{
    const bool rtl = QGuiApplication::layoutDirection() == Qt::RightToLeft;
    const QString number =
        certificateNumber(QString::fromStdString(in.session.sensorId), in.issuedUtc);
    PageLayout page(
        painter, printablePx, dpi, rtl,
        [&](int p) {
            return pages > 0 ? Certificate::tr("Calibration certificate %1 · page %2 of %3")
                                   .arg(number, QLocale().toString(p), QLocale().toString(pages))
                             : Certificate::tr("Calibration certificate %1 · page %2")
                                   .arg(number, QLocale().toString(p));
        },
        newPage);
    certificatePage(page, in);
    if (firstPageOnly)
        return page.pages();
    // What stands behind page 1, for a reader of certificates.
    page.pageBreak();
    method(page, in);
    uncertaintySection(page, in);
    temperatureRange(page, in);
    verification(page, in);
    undetermined(page, in);
    previousCalibration(page, in);
    // The trial data, for the specialist.
    page.pageBreak();
    page.title(Certificate::tr("Annex A — trial data"));
    coefficients(page, in);
    datasheet(page, in);
    trials(page, in);
    modelSelection(page, in);
    page.space(4.0);
    page.statement(Certificate::tr("End of certificate %1.").arg(number));
    return page.pages();
}

/// The certificate as a PDF into `device`; its number of pages in `pages`.
bool paintPdf(const CertificateInput &in, QIODevice &device, int totalPages, int &pages)
{
    QPdfWriter writer(&device);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(kPageMarginsMm, QPageLayout::Millimeter);
    writer.setResolution(300);
    writer.setTitle(
        Certificate::tr("Calibration certificate %1")
            .arg(certificateNumber(QString::fromStdString(in.session.sensorId), in.issuedUtc)));
    writer.setCreator(in.software);
    QPainter painter;
    if (!painter.begin(&writer))
        return false;
    const QRect printable = writer.pageLayout().paintRectPixels(writer.resolution());
    pages = layCertificate(
        painter, QSizeF(printable.size()), writer.resolution(),
        [&writer] { return writer.newPage(); }, in, totalPages, false);
    painter.end();
    return true;
}

/// The number of pages of the certificate (laid out once into memory).
int certificatePages(const CertificateInput &in)
{
    QBuffer scratch;
    scratch.open(QIODevice::WriteOnly);
    int pages = 0;
    return paintPdf(in, scratch, 0, pages) ? pages : 0;
}

} // namespace

bool writeCertificatePdf(const CertificateInput &in, const QString &fileName, QString &error)
{
    const QString refusal = certificateRefusal(in);
    if (!refusal.isEmpty() && !in.force) {
        error = Certificate::tr("%1: refused: not a valid calibration: %2 (nothing was written)")
                    .arg(fileName, refusal);
        return false;
    }
    // Laid out twice: once to count the pages ("page 2 of 5" in every footer), then for the
    // file. Painted into memory, then written by the one output writer (core/io/output_file.h): a
    // device, FIFO or link named as the output is treated as every verb treats it.
    const int total = certificatePages(in);
    QBuffer file;
    file.open(QIODevice::WriteOnly);
    int pages = 0;
    if (!paintPdf(in, file, total, pages)) {
        error = fileName + QStringLiteral(": cannot start the PDF");
        return false;
    }
    return json::writeBytesFile(fileName, file.data(), error);
}

QImage certificateFirstPage(const CertificateInput &in, double dpi)
{
    // Laid out at the PDF's resolution and scaled down: the fonts' metrics of a low-resolution
    // raster (advances rounded to whole pixels) would break the lines elsewhere, and page 1
    // would not be the PDF's page 1.
    constexpr int kLayoutDpi = 300;
    const QPageLayout layout(QPageSize(QPageSize::A4), QPageLayout::Portrait, kPageMarginsMm,
                             QPageLayout::Millimeter);
    const QSize full = layout.fullRectPixels(qRound(dpi)).size();
    QImage image(full, QImage::Format_RGB32);
    image.fill(Qt::white);
    const auto dotsPerMeter = [&image](double d) {
        image.setDotsPerMeterX(qRound(d / 0.0254));
        image.setDotsPerMeterY(qRound(d / 0.0254));
    };
    dotsPerMeter(kLayoutDpi); // what the fonts are sized for
    const QRect printable = layout.paintRectPixels(kLayoutDpi);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    painter.scale(dpi / kLayoutDpi, dpi / kLayoutDpi);
    painter.translate(printable.topLeft());
    layCertificate(
        painter, QSizeF(printable.size()), kLayoutDpi, [] { return false; }, in,
        certificatePages(in), true);
    painter.end();
    dotsPerMeter(dpi);
    return image;
}

} // namespace accelcal::ui
