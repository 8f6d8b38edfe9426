#include "adapters/formats/fit_coefficients.h"

#include "accelcal_version.h"
#include "adapters/formats/json_util.h"
#include "adapters/formats/noise_json.h"
#include "core/base/strformat.h"
#include "core/model/constants.h"

#include <QDateTime>
#include <QJsonArray>

#include <utility>
#include <vector>

namespace accelcal {

QJsonObject fitOptionsJson(const FitOptions &opt)
{
    QJsonObject o{{QStringLiteral("model"), QString::fromStdString(toString(opt.model))},
                  {QStringLiteral("caliper_resolution_mm"), opt.caliperSigmaMm},
                  {QStringLiteral("robust"), opt.robust}};
    if (opt.fixturePrecisionDeg >= 0.0)
        o[QStringLiteral("fixture_precision_deg")] = opt.fixturePrecisionDeg;
    if (opt.requireUMg > 0.0)
        o[QStringLiteral("require_u_mg")] = opt.requireUMg;
    return o;
}

FitOptions fitOptionsFromJson(const QJsonObject &fit, const std::string &fileName)
{
    FitOptions opt;
    const json::Path p = json::Path(fileName).key(QStringLiteral("fit"));
    if (fit.contains(QStringLiteral("noise_model"))) {
        const QJsonValue v = fit.value(QStringLiteral("noise_model"));
        if (!v.isObject())
            p.key(QStringLiteral("noise_model"))
                .fail("expected an object, found " + json::typeName(v).toStdString());
        opt.noise = noiseTermsFromJson(v.toObject(), fileName, "fit.noise_model");
    }
    if (!fit.contains(QStringLiteral("options")))
        return opt;
    const QJsonObject o = json::requireObject(fit, QStringLiteral("options"), p);
    const json::Path po = p.key(QStringLiteral("options"));
    if (o.contains(QStringLiteral("model"))) {
        const QString m = json::requireString(o, QStringLiteral("model"), po);
        if (!parseModelChoice(m.toStdString(), opt.model))
            po.key(QStringLiteral("model"))
                .fail("expected \"auto\", \"linear\" or \"quadratic\", found " +
                      quoteInput(m.toStdString()));
    }
    // The ranges `accelcal fit` accepts for the same options.
    const auto positive = [&](const QString &key, double max, double fallback) {
        const double x = json::optionalNumber(o, key, po, fallback);
        if (!(x > 0.0 && x <= max))
            po.key(key).fail(strformat("expected a number in (0, %g], found %g", max, x));
        return x;
    };
    opt.caliperSigmaMm =
        positive(QStringLiteral("caliper_resolution_mm"), 10.0, opt.caliperSigmaMm);
    if (o.contains(QStringLiteral("fixture_precision_deg")))
        opt.fixturePrecisionDeg = positive(QStringLiteral("fixture_precision_deg"), 10.0, 0.0);
    if (o.contains(QStringLiteral("require_u_mg")))
        opt.requireUMg = positive(QStringLiteral("require_u_mg"), 1e4, 0.0);
    opt.robust = json::optionalBool(o, QStringLiteral("robust"), po, opt.robust);
    return opt;
}

QJsonObject fitInfoJson(const FitResult &f)
{
    QJsonObject o{{QStringLiteral("method"), QStringLiteral("slide+static")},
                  {QStringLiteral("trials"), f.usedTrials},
                  {QStringLiteral("condition"), f.condition},
                  {QStringLiteral("rms_static_mps2"), f.rmsStaticMps2},
                  {QStringLiteral("rms_displacement_mm"), f.rmsDisplacementMm},
                  {QStringLiteral("variant"), QString::fromStdString(describe(f.variant))},
                  {QStringLiteral("chi2"), f.chi2},
                  {QStringLiteral("dof"), f.dof},
                  {QStringLiteral("sigma_scaled_by_chi2"), f.covarianceScaled},
                  {QStringLiteral("fixture_precision_deg"), f.fixturePrecisionDeg},
                  {QStringLiteral("options"), fitOptionsJson(f.options)}};
    if (f.options.noise)
        o[QStringLiteral("noise_model")] = noiseModelJson(*f.options.noise);
    return o;
}

void stampCoefficients(CoefficientsFile &c)
{
    c.createdUtc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    c.software = QStringLiteral(ACCELCAL_SOFTWARE);
}

CoefficientsFile coefficientsFromFit(const FitResult &f, const SessionInfo &info)
{
    CoefficientsFile c;
    c.sensorId = QString::fromStdString(info.sensorId);
    c.units = QString::fromStdString(info.units);
    c.model = f.model;
    c.sigma = f.sigma;
    c.fit = fitInfoJson(f);
    stampCoefficients(c);
    return c;
}

namespace {

QJsonObject figureJson(const Figure &f)
{
    QJsonObject o{{QStringLiteral("value"), f.value}, {QStringLiteral("sigma"), f.sigma}};
    if (f.limit > 0.0) {
        o[QStringLiteral("limit")] = f.limit;
        o[QStringLiteral("outside")] = f.outside;
    }
    return o;
}

} // namespace

namespace {

/// The datasheet figures' problem as a file recorded it (its English): the code whose words
/// these are, or the text as it is (a file from before the codes, or with other words).
Diagnosis datasheetProblemFrom(const std::string &text)
{
    for (DiagnosisCode c :
         {DiagnosisCode::DatasheetTSingular, DiagnosisCode::DatasheetNoZeroReading,
          DiagnosisCode::DatasheetZeroDiagonal, DiagnosisCode::DatasheetNotPropagated})
        if (text == diagnosisInfo(c).english)
            return {c, {}, {}};
    return {DiagnosisCode::DatasheetAsRecorded, {DiagnosisArg::name(text)}, {}};
}

} // namespace

QJsonObject datasheetFiguresJson(const DatasheetFigures &d)
{
    if (!d.valid)
        return QJsonObject{
            {QStringLiteral("available"), false},
            {QStringLiteral("problem"), QString::fromStdString(d.problem.english())}};
    static const char *const axis[3] = {"x", "y", "z"};
    QJsonArray axes;
    for (int i = 0; i < 3; ++i) {
        const AxisFigures &a = d.axis[static_cast<std::size_t>(i)];
        QJsonObject o{{QStringLiteral("axis"), QLatin1String(axis[i])},
                      {QStringLiteral("sensitivity_lsb_per_g"), figureJson(a.sensitivity)},
                      {QStringLiteral("zero_g_offset_counts"), figureJson(a.offsetCounts)},
                      {QStringLiteral("zero_g_offset_mg"), figureJson(a.offsetMg)}};
        if (d.hasNominal)
            o[QStringLiteral("sensitivity_deviation_pct")] = figureJson(a.deviationPct);
        QJsonArray cross;
        for (std::size_t k = 0; k < 2; ++k)
            cross.append(QJsonObject{{QStringLiteral("to"), QLatin1String(axis[a.crossTo[k]])},
                                     {QStringLiteral("mrad"), figureJson(a.crossMrad[k])},
                                     {QStringLiteral("pct"), figureJson(a.crossPct[k])}});
        o[QStringLiteral("cross_axis")] = cross;
        if (d.quadratic)
            o[QStringLiteral("nonlinearity_ug_per_g2")] = figureJson(a.nonlinearityUgPerG2);
        axes.append(o);
    }
    QJsonObject o{{QStringLiteral("available"), true},
                  {QStringLiteral("definitions"), QStringLiteral("docs/physics.md §6")},
                  {QStringLiteral("axes"), axes},
                  {QStringLiteral("non_orthogonality_mrad"),
                   QJsonObject{{QStringLiteral("xy"), figureJson(d.nonOrthogonalityMrad[0])},
                               {QStringLiteral("yz"), figureJson(d.nonOrthogonalityMrad[1])},
                               {QStringLiteral("zx"), figureJson(d.nonOrthogonalityMrad[2])}}}};
    if (d.hasNominal)
        o[QStringLiteral("nominal_scale")] = d.nominalScale;
    if (d.limits) {
        o[QStringLiteral("part")] = QString::fromStdString(d.limits->part);
        QJsonArray outside;
        for (const std::string &s : d.outside)
            outside.append(QString::fromStdString(s));
        o[QStringLiteral("outside")] = outside;
        if (!d.outside.empty())
            o[QStringLiteral("advice")] = QLatin1String(kDatasheetAdvice);
    }
    return o;
}

QJsonObject jointFitInfoJson(const JointResult &j)
{
    QJsonObject o = fitInfoJson(j.fit);
    o[QStringLiteral("method")] = QStringLiteral("joint");
    o[QStringLiteral("fixture_prior_deg")] = j.fit.fixturePrecisionDeg;
    o[QStringLiteral("norm_rows")] = j.normRows;
    o[QStringLiteral("orientation_rows")] = j.orientationRows;
    o[QStringLiteral("slide_rows")] = j.slideRows;
    o[QStringLiteral("poses")] = j.poses;
    o[QStringLiteral("rms_norm_mps2")] = j.rmsNormMps2;
    o[QStringLiteral("gauss_newton_iterations")] = j.iterations;
    if (j.sensitivity.rows.empty())
        return o;
    QJsonArray rows;
    for (const PriorSensitivityRow &r : j.sensitivity.rows) {
        QJsonObject row{{QStringLiteral("label"), QString::fromStdString(r.label)},
                        {QStringLiteral("scale"), r.scale},
                        {QStringLiteral("determined"), r.determined}};
        if (r.scale > 0.0)
            row[QStringLiteral("prior_deg")] = r.priorDeg;
        if (r.determined) {
            row[QStringLiteral("max_output_change_mps2")] = r.maxOutputChangeMps2;
            row[QStringLiteral("max_parameter_change_sigma")] = r.maxParameterChangeSigma;
            row[QStringLiteral("parameter")] = QString::fromStdString(r.worstParameter);
        }
        if (!r.note.empty())
            row[QStringLiteral("note")] = QString::fromStdString(r.note);
        rows.append(row);
    }
    o[QStringLiteral("prior_sensitivity")] = rows;
    o[QStringLiteral("prior_dependence")] =
        j.sensitivity.strong ? QStringLiteral("strong") : QStringLiteral("weak");
    return o;
}

CoefficientsFile coefficientsFromJointFit(const JointResult &j, const SessionInfo &info)
{
    CoefficientsFile c = coefficientsFromFit(j.fit, info);
    c.fit = jointFitInfoJson(j);
    return c;
}

std::optional<CoefficientsFile> coefficientsOf(const SessionFitOutcome &o, const SessionInfo &info)
{
    if (!o.fit.determined)
        return std::nullopt;
    CoefficientsFile c =
        o.joint ? coefficientsFromJointFit(*o.joint, info) : coefficientsFromFit(o.fit, info);
    if (!o.fit.exportable())
        c.forced = QString::fromStdString(o.fit.whyNotExportable());
    c.temperature = o.temperature;
    c.temperatureRecorded = true;
    // What comparing this calibration with a later one needs (accelcal compare, history).
    if (o.figures)
        c.fit[QStringLiteral("datasheet_figures")] = datasheetFiguresJson(*o.figures);
    if (o.uncertainty)
        c.fit[QStringLiteral("expanded_uncertainty")] = expandedUncertaintyJson(*o.uncertainty);
    return c;
}

QJsonArray expandedUncertaintyJson(const ExpandedUncertainty &u)
{
    QJsonArray out;
    for (const ExpandedUncertaintyRecord &r : expandedUncertaintyRecords(u)) {
        QJsonArray budget;
        for (const UncertaintyBudgetEntry &b : r.budget)
            budget.append(QJsonObject{{QStringLiteral("source"), QString::fromStdString(b.source)},
                                      {QStringLiteral("variance_mps2_squared"), b.variance},
                                      {QStringLiteral("fraction"), b.fraction}});
        out.append(
            QJsonObject{{QStringLiteral("range"), QString::fromStdString(r.range)},
                        {QStringLiteral("axis"), QString::fromStdString(r.axis)},
                        {QStringLiteral("min_g"), r.minG},
                        {QStringLiteral("max_g"), r.maxG},
                        {QStringLiteral("coverage_factor"), r.coverageFactor},
                        {QStringLiteral("points"), r.points},
                        {QStringLiteral("worst_mps2"), r.worstMps2},
                        {QStringLiteral("rms_mps2"), r.rmsMps2},
                        {QStringLiteral("worst_mg"), r.worstMg},
                        {QStringLiteral("rms_mg"), r.rmsMg},
                        {QStringLiteral("sample_noise_sigma_mps2"), r.sampleNoiseSigmaMps2},
                        {QStringLiteral("sample_expanded_worst_mps2"), r.sampleExpandedWorstMps2},
                        {QStringLiteral("budget"), budget}});
    }
    return out;
}

namespace {

Figure figureFromJson(const QJsonObject &o, const QString &key, const json::Path &p)
{
    const QJsonObject f = json::requireObject(o, key, p);
    const json::Path pf = p.key(key);
    Figure r;
    r.value = json::requireNumber(f, QStringLiteral("value"), pf);
    r.sigma = json::requireNumber(f, QStringLiteral("sigma"), pf);
    if (r.sigma < 0.0)
        pf.key(QStringLiteral("sigma")).fail("a 1σ must not be negative");
    if (f.contains(QStringLiteral("limit"))) {
        r.limit = json::requireNumber(f, QStringLiteral("limit"), pf);
        r.outside = json::requireBool(f, QStringLiteral("outside"), pf);
    }
    return r;
}

int axisIndex(const QString &name)
{
    return name == QLatin1String("x")   ? 0
           : name == QLatin1String("y") ? 1
           : name == QLatin1String("z") ? 2
                                        : -1;
}

} // namespace

std::optional<DatasheetFigures> datasheetFiguresFromJson(const QJsonObject &fit,
                                                         const std::string &fileName)
{
    if (!fit.contains(QStringLiteral("datasheet_figures")))
        return std::nullopt;
    const json::Path pfit = json::Path(fileName).key(QStringLiteral("fit"));
    const QJsonObject o = json::requireObject(fit, QStringLiteral("datasheet_figures"), pfit);
    const json::Path p = pfit.key(QStringLiteral("datasheet_figures"));
    DatasheetFigures d;
    if (!json::requireBool(o, QStringLiteral("available"), p)) {
        d.valid = false;
        d.problem = datasheetProblemFrom(
            json::requireString(o, QStringLiteral("problem"), p).toStdString());
        return d;
    }
    d.valid = true;
    d.hasNominal = o.contains(QStringLiteral("nominal_scale"));
    if (d.hasNominal) {
        d.nominalScale = json::requireNumber(o, QStringLiteral("nominal_scale"), p);
        if (!(d.nominalScale > 0.0))
            p.key(QStringLiteral("nominal_scale")).fail("expected a scale above 0 LSB/g");
    }
    const QJsonArray axes = json::requireArray(o, QStringLiteral("axes"), p);
    const json::Path pa = p.key(QStringLiteral("axes"));
    if (axes.size() != 3)
        pa.fail("expected 3 axes (x, y, z), found " + std::to_string(axes.size()));
    for (qsizetype i = 0; i < 3; ++i) {
        const json::Path pi = pa.index(i);
        if (!axes.at(i).isObject())
            pi.fail("expected an object, found " + json::typeName(axes.at(i)).toStdString());
        const QJsonObject ax = axes.at(i).toObject();
        if (axisIndex(json::requireString(ax, QStringLiteral("axis"), pi)) != i)
            pi.key(QStringLiteral("axis")).fail(std::string("expected \"") + "xyz"[i] + "\"");
        AxisFigures &a = d.axis[static_cast<std::size_t>(i)];
        a.sensitivity = figureFromJson(ax, QStringLiteral("sensitivity_lsb_per_g"), pi);
        a.offsetCounts = figureFromJson(ax, QStringLiteral("zero_g_offset_counts"), pi);
        a.offsetMg = figureFromJson(ax, QStringLiteral("zero_g_offset_mg"), pi);
        if (d.hasNominal)
            a.deviationPct = figureFromJson(ax, QStringLiteral("sensitivity_deviation_pct"), pi);
        // Nonlinearity: on every axis (a quadratic model) or on none.
        const bool quadratic = ax.contains(QStringLiteral("nonlinearity_ug_per_g2"));
        if (i == 0)
            d.quadratic = quadratic;
        else if (quadratic != d.quadratic)
            pi.fail(quadratic ? "a nonlinearity here but not on axis x"
                              : "no nonlinearity_ug_per_g2 here but one on axis x");
        if (quadratic)
            a.nonlinearityUgPerG2 =
                figureFromJson(ax, QStringLiteral("nonlinearity_ug_per_g2"), pi);
        const QJsonArray cross = json::requireArray(ax, QStringLiteral("cross_axis"), pi);
        const json::Path pc = pi.key(QStringLiteral("cross_axis"));
        if (cross.size() != 2)
            pc.fail("expected 2 entries (the two other axes), found " +
                    std::to_string(cross.size()));
        for (qsizetype k = 0; k < 2; ++k) {
            const json::Path pk = pc.index(k);
            if (!cross.at(k).isObject())
                pk.fail("expected an object, found " + json::typeName(cross.at(k)).toStdString());
            const QJsonObject c = cross.at(k).toObject();
            const int to = axisIndex(json::requireString(c, QStringLiteral("to"), pk));
            // The other two axes, in x, y, z order (datasheet_figures.h).
            const int expected = static_cast<int>(k == 0 ? (i == 0 ? 1 : 0) : (i == 2 ? 1 : 2));
            if (to != expected)
                pk.key(QStringLiteral("to"))
                    .fail(std::string("expected \"") + "xyz"[expected] + "\"");
            a.crossTo[static_cast<std::size_t>(k)] = to;
            a.crossMrad[static_cast<std::size_t>(k)] =
                figureFromJson(c, QStringLiteral("mrad"), pk);
            a.crossPct[static_cast<std::size_t>(k)] = figureFromJson(c, QStringLiteral("pct"), pk);
        }
    }
    const QJsonObject no = json::requireObject(o, QStringLiteral("non_orthogonality_mrad"), p);
    const json::Path pn = p.key(QStringLiteral("non_orthogonality_mrad"));
    const char *const pairs[3] = {"xy", "yz", "zx"};
    for (std::size_t k = 0; k < 3; ++k)
        d.nonOrthogonalityMrad[k] = figureFromJson(no, QLatin1String(pairs[k]), pn);
    if (o.contains(QStringLiteral("outside"))) {
        const QJsonArray outside = json::requireArray(o, QStringLiteral("outside"), p);
        for (qsizetype k = 0; k < outside.size(); ++k) {
            if (!outside.at(k).isString())
                p.key(QStringLiteral("outside"))
                    .index(k)
                    .fail("expected a string, found " +
                          json::typeName(outside.at(k)).toStdString());
            d.outside.push_back(outside.at(k).toString().toStdString());
        }
    }
    return d;
}

namespace {

/// The expanded_uncertainty records of a `fit` object whose range is "1g", each with its path,
/// checked as worstUncertaintyFromJson() states. Empty when the file has none.
std::vector<std::pair<QJsonObject, json::Path>> recordsAt1g(const QJsonObject &fit,
                                                            const std::string &fileName)
{
    std::vector<std::pair<QJsonObject, json::Path>> out;
    if (!fit.contains(QStringLiteral("expanded_uncertainty")))
        return out;
    const json::Path pfit = json::Path(fileName).key(QStringLiteral("fit"));
    const QJsonArray records =
        json::requireArray(fit, QStringLiteral("expanded_uncertainty"), pfit);
    const json::Path p = pfit.key(QStringLiteral("expanded_uncertainty"));
    for (qsizetype i = 0; i < records.size(); ++i) {
        const json::Path pi = p.index(i);
        if (!records.at(i).isObject())
            pi.fail("expected an object, found " + json::typeName(records.at(i)).toStdString());
        const QJsonObject r = records.at(i).toObject();
        if (json::requireString(r, QStringLiteral("range"), pi) != QLatin1String("1g"))
            continue;
        if (!(json::requireNumber(r, QStringLiteral("worst_mg"), pi) >= 0.0))
            pi.key(QStringLiteral("worst_mg")).fail("an uncertainty must not be negative");
        if (!(json::requireNumber(r, QStringLiteral("coverage_factor"), pi) > 0.0))
            pi.key(QStringLiteral("coverage_factor")).fail("expected a coverage factor above 0");
        json::requireString(r, QStringLiteral("axis"), pi);
        out.emplace_back(r, pi);
    }
    return out;
}

} // namespace

std::optional<WorstUncertainty> worstUncertaintyFromJson(const QJsonObject &fit,
                                                         const std::string &fileName)
{
    std::optional<WorstUncertainty> worst;
    for (const auto &[r, pi] : recordsAt1g(fit, fileName)) {
        WorstUncertainty u;
        u.mg = r.value(QStringLiteral("worst_mg")).toDouble();
        u.coverageFactor = r.value(QStringLiteral("coverage_factor")).toDouble();
        u.axis = r.value(QStringLiteral("axis")).toString().toStdString();
        if (!worst || u.mg > worst->mg)
            worst = u;
    }
    return worst;
}

std::optional<std::array<StoredAxisUncertainty, 3>>
axisUncertaintyAt1gFromJson(const QJsonObject &fit, const std::string &fileName)
{
    std::array<StoredAxisUncertainty, 3> axes;
    std::array<bool, 3> seen{false, false, false};
    for (const auto &[r, pi] : recordsAt1g(fit, fileName)) {
        const QString name = r.value(QStringLiteral("axis")).toString();
        int i = -1;
        for (int a = 0; a < 3; ++a)
            if (name == QLatin1String(kAxisName[a]))
                i = a;
        if (i < 0)
            pi.key(QStringLiteral("axis")).fail("expected \"x\", \"y\" or \"z\"");
        StoredAxisUncertainty &a = axes[static_cast<std::size_t>(i)];
        a.worstMps2 = json::requireNumber(r, QStringLiteral("worst_mps2"), pi);
        a.coverageFactor = r.value(QStringLiteral("coverage_factor")).toDouble();
        a.sampleNoiseSigmaMps2 =
            json::requireNumber(r, QStringLiteral("sample_noise_sigma_mps2"), pi);
        if (!(a.worstMps2 >= 0.0) || !(a.sampleNoiseSigmaMps2 >= 0.0))
            pi.fail("an uncertainty must not be negative");
        seen[static_cast<std::size_t>(i)] = true;
    }
    if (!(seen[0] && seen[1] && seen[2]))
        return std::nullopt;
    return axes;
}

QJsonObject noiseModelJson(const NoiseModel &m)
{
    return QJsonObject{{QStringLiteral("units"), QStringLiteral("raw units")},
                       {QStringLiteral("white_noise_density"), json::toJson(m.whiteNoiseDensity)},
                       {QStringLiteral("bias_instability"), json::toJson(m.biasInstability)}};
}

} // namespace accelcal
