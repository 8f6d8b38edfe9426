#include "ui/report/result_table.h"

#include "ui/i18n/diagnosis_text.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace accelcal::ui {

namespace {

class ResultText
{
    Q_DECLARE_TR_FUNCTIONS(ResultText)
};

const char *const kResultAxis[3] = {"x", "y", "z"};

/// Numbers of the result table: the caller's locale without group separators.
struct ResultFormat
{
    QLocale loc;

    QString fixed(double v, int decimals) const
    {
        return std::isfinite(v) ? loc.toString(v, 'f', decimals) : QStringLiteral("—");
    }
    QString num(double v, int digits) const
    {
        return std::isfinite(v) ? loc.toString(v, 'g', digits) : QStringLiteral("—");
    }
    /// value ± U, both to U's second significant digit (at most `maxDecimals` decimals); the
    /// value alone, to `maxDecimals`, when there is no U.
    QString valueU(double value, double u, int maxDecimals) const
    {
        if (!(u > 0.0) || !std::isfinite(u))
            return leftToRight(fixed(value, maxDecimals));
        const int decimals =
            std::clamp(1 - static_cast<int>(std::floor(std::log10(u))), 0, maxDecimals);
        return leftToRight(
            ResultText::tr("%1 ± %2").arg(fixed(value, decimals), fixed(u, decimals)));
    }
    /// A formula kept left to right in a right-to-left language: without it the bidi algorithm
    /// puts "−1.35 ± 0.01" value first but "40.6 ± 2.1" U first (embedded, U+202A … U+202C).
    QString leftToRight(const QString &text) const
    {
        return loc.textDirection() == Qt::RightToLeft ? QChar(0x202A) + text + QChar(0x202C) : text;
    }
};

QString figureName(const FigureConformity &f)
{
    const QLatin1String axis(kResultAxis[f.axis]);
    if (f.key == "sensitivity_deviation_pct")
        return ResultText::tr("sensitivity deviation, axis %1").arg(axis);
    if (f.key == "zero_g_offset_mg")
        return ResultText::tr("zero-g offset, axis %1").arg(axis);
    if (f.key == "cross_axis_pct")
        return ResultText::tr("cross-axis to %1, axis %2")
            .arg(QLatin1String(kResultAxis[std::clamp(f.crossTo, 0, 2)]), axis);
    return ResultText::tr("nonlinearity, axis %1").arg(axis);
}

/// The figures of `s` with the outcome `c`, named and joined.
QString namesWith(const ConformityStatement &s, Conformity c)
{
    QStringList names;
    for (const FigureConformity &f : s.figures)
        if (f.verdict == c)
            names << figureName(f);
    return names.join(ResultText::tr("; "));
}

/// The conformity cell of a row: the outcome of its figures, by axis when they differ.
QString rowVerdict(const ConformityStatement &s, const std::string &key, int crossTo)
{
    std::vector<const FigureConformity *> mine;
    for (const FigureConformity &f : s.figures)
        if (f.key == key && (key != "cross_axis_pct" || f.crossTo == crossTo))
            mine.push_back(&f);
    if (mine.empty())
        return QStringLiteral("—");
    const bool same = std::all_of(mine.begin(), mine.end(), [&](const FigureConformity *f) {
        return f->verdict == mine.front()->verdict;
    });
    if (same)
        return conformityWord(mine.front()->verdict);
    QStringList parts;
    for (const FigureConformity *f : mine)
        parts << ResultText::tr("%1: %2").arg(QLatin1String(kResultAxis[f->axis]),
                                              conformityWord(f->verdict));
    return parts.join(ResultText::tr("; "));
}

} // namespace

QString conformityWord(Conformity c)
{
    switch (c) {
    case Conformity::Conforms:
        return ResultText::tr("conforms");
    case Conformity::DoesNotConform:
        return ResultText::tr("does not conform");
    case Conformity::Indeterminate:
        break;
    }
    return ResultText::tr("indeterminate");
}

ResultTable resultTable(const DatasheetFigures &d, const ResultOptions &options,
                        const QLocale &locale)
{
    ResultFormat f{locale};
    f.loc.setNumberOptions(f.loc.numberOptions() | QLocale::OmitGroupSeparator);
    ResultTable t;
    const double k = options.coverageFactor;
    const QString kText = f.num(k, 3);
    t.header = QStringList{ResultText::tr("Figure (value ± U)"),
                           QStringLiteral("x"),
                           QStringLiteral("y"),
                           QStringLiteral("z"),
                           ResultText::tr("Datasheet limit"),
                           ResultText::tr("Conformity")};
    if (!d.valid) {
        t.caption =
            ResultText::tr("The result cannot be stated: %1.").arg(diagnosisText(d.problem));
        t.statement = options.validCalibration
                          ? ResultText::tr("No statement of conformity: the result cannot be "
                                           "stated.")
                          : ResultText::tr("Not a valid calibration: no conformity statement.");
        return t;
    }
    const QString part = d.limits ? QString::fromStdString(d.limits->part) : QString();
    t.caption = options.withUncertainty
                    ? ResultText::tr("Per sensor axis: the value ± U, its expanded uncertainty "
                                     "(coverage factor k = %1, about 95 %). Cross-axis to j: the "
                                     "axis's reading per g along fixture axis j, in % of its "
                                     "sensitivity.")
                          .arg(kText)
                    : ResultText::tr("Per sensor axis, without uncertainties: the coefficients "
                                     "file gives none. Cross-axis to j: the axis's reading per g "
                                     "along fixture axis j, in % of its sensitivity.");
    if (d.limits)
        t.caption += QLatin1Char(' ') + ResultText::tr("Limits: the %1 datasheet.").arg(part);

    const ConformityStatement s = conformityStatement(d, k, options.withUncertainty);
    const bool judged = s.stated && options.validCalibration;
    auto uOf = [&](const Figure &fig) { return options.withUncertainty ? k * fig.sigma : 0.0; };
    auto limitText = [&](double limit, const QString &unit) {
        return limit > 0.0 ? ResultText::tr("±%1 %2").arg(f.num(limit, 6), unit)
                           : QStringLiteral("—");
    };
    auto ax = [&](int i) -> const AxisFigures & { return d.axis[static_cast<std::size_t>(i)]; };
    const QString none = QStringLiteral("—");
    auto add = [&](const QString &name, auto cell, const QString &limit, const std::string &key,
                   int crossTo) {
        QStringList row{name};
        for (int i = 0; i < 3; ++i)
            row << cell(i);
        row << limit << (judged && !key.empty() ? rowVerdict(s, key, crossTo) : none);
        t.rows.push_back(row);
    };

    add(
        ResultText::tr("Sensitivity (LSB/g)"),
        [&](int i) { return f.valueU(ax(i).sensitivity.value, uOf(ax(i).sensitivity), 2); }, none,
        {}, -1);
    if (d.hasNominal)
        add(
            ResultText::tr("Deviation from nominal %1 (%)").arg(f.num(d.nominalScale, 6)),
            [&](int i) { return f.valueU(ax(i).deviationPct.value, uOf(ax(i).deviationPct), 4); },
            limitText(ax(0).deviationPct.limit, QStringLiteral("%")), "sensitivity_deviation_pct",
            -1);
    {
        // The offset limit may differ per axis (the MPU-6050's z): one per axis when it does.
        QString limit = none;
        if (ax(0).offsetMg.limit > 0.0) {
            const bool same = ax(0).offsetMg.limit == ax(1).offsetMg.limit &&
                              ax(0).offsetMg.limit == ax(2).offsetMg.limit;
            limit = same ? limitText(ax(0).offsetMg.limit, ResultText::tr("mg"))
                         : ResultText::tr("±%1, ±%2, ±%3 mg")
                               .arg(f.num(ax(0).offsetMg.limit, 6), f.num(ax(1).offsetMg.limit, 6),
                                    f.num(ax(2).offsetMg.limit, 6));
        }
        add(
            ResultText::tr("Zero-g offset (mg)"),
            [&](int i) { return f.valueU(ax(i).offsetMg.value, uOf(ax(i).offsetMg), 3); }, limit,
            "zero_g_offset_mg", -1);
    }
    for (int j = 0; j < 3; ++j) {
        double limit = 0.0;
        auto cross = [&](int i) -> const Figure * {
            for (std::size_t c = 0; c < 2; ++c)
                if (ax(i).crossTo[c] == j)
                    return &ax(i).crossPct[c];
            return nullptr;
        };
        for (int i = 0; i < 3; ++i)
            if (const Figure *c = cross(i))
                limit = std::max(limit, c->limit);
        add(
            ResultText::tr("Cross-axis to %1 (%)").arg(QLatin1String(kResultAxis[j])),
            [&](int i) {
                const Figure *c = cross(i);
                return c ? f.valueU(c->value, uOf(*c), 3) : none;
            },
            limitText(limit, QStringLiteral("%")), "cross_axis_pct", j);
    }
    if (d.quadratic) {
        const Figure &n0 = ax(0).nonlinearityUgPerG2;
        add(
            ResultText::tr("Nonlinearity (µg/g²)"),
            [&](int i) {
                return f.valueU(ax(i).nonlinearityUgPerG2.value, uOf(ax(i).nonlinearityUgPerG2), 0);
            },
            limitText(n0.limit, QStringLiteral("µg/g²")), "nonlinearity_ug_per_g2", -1);
    } else {
        t.notes << ResultText::tr("Nonlinearity: not measured (a linear model was fitted).");
    }

    // The statement of conformity.
    if (!options.validCalibration) {
        t.statement = ResultText::tr("Not a valid calibration: no conformity statement.");
        return t;
    }
    if (!s.stated) {
        const QString why =
            !d.limits ? ResultText::tr("the session names no known part (sensor.part), so there "
                                       "are no datasheet limits to compare with")
            : !options.withUncertainty
                ? ResultText::tr("the coefficients file gives no uncertainties, and the decision "
                                 "rule needs them")
                : ResultText::tr("no figure has a datasheet limit");
        t.statement = ResultText::tr("No statement of conformity: %1.").arg(why);
        return t;
    }
    t.stated = true;
    t.overall = s.overall;
    const QString total = f.loc.toString(static_cast<int>(s.figures.size()));
    auto count = [&](Conformity c) { return f.loc.toString(s.count(c)); };
    switch (s.overall) {
    case Conformity::Conforms:
        t.statement = ResultText::tr("Conforms to the %1 datasheet: for all %2 figures with a "
                                     "datasheet limit, the value ± U lies inside the limit.")
                          .arg(part, total);
        break;
    case Conformity::DoesNotConform:
        t.statement =
            ResultText::tr("Does not conform to the %1 datasheet: for %2 of %3 figures the value "
                           "∓ U lies outside the limit (%4).")
                .arg(part, count(Conformity::DoesNotConform), total,
                     namesWith(s, Conformity::DoesNotConform));
        if (s.count(Conformity::Indeterminate) > 0)
            t.statement += QLatin1Char(' ') + ResultText::tr("Indeterminate for %1 more (%2).")
                                                  .arg(count(Conformity::Indeterminate),
                                                       namesWith(s, Conformity::Indeterminate));
        break;
    case Conformity::Indeterminate:
        t.statement = ResultText::tr("Indeterminate against the %1 datasheet: no figure lies "
                                     "outside its limit, but for %2 of %3 figures the interval "
                                     "value ± U reaches over the limit (%4), so conformity can be "
                                     "neither stated nor denied.")
                          .arg(part, count(Conformity::Indeterminate), total,
                               namesWith(s, Conformity::Indeterminate));
        break;
    }
    t.rule = ResultText::tr(
                 "Decision rule: a statement with a guard band equal to U (ILAC-G8:09/2019, "
                 "4.2.3; JCGM 106:2012). A figure conforms when its value ± U lies inside the "
                 "datasheet limit; it does not conform when its value ∓ U lies outside the "
                 "limit; otherwise it is indeterminate. The part's statement is the worst of "
                 "its figures'. U = k·u with k = %1; u is the figure's standard uncertainty, "
                 "propagated from the calibration's parameter covariance.")
                 .arg(kText);
    return t;
}

} // namespace accelcal::ui
