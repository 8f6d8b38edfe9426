#include "ui/report/uncertainty_table.h"

#include "ui/i18n/diagnosis_text.h"

#include <QCoreApplication>

#include <cmath>

namespace accelcal::ui {

namespace {

class UncertaintyText
{
    Q_DECLARE_TR_FUNCTIONS(UncertaintyText)
};

struct Fmt
{
    QLocale loc; ///< the caller's, without group separators
    double g;    ///< the session's gravity: mg = 1e-3·g

    QString fixed(double v, int decimals) const
    {
        return std::isfinite(v) ? loc.toString(v, 'f', decimals) : QStringLiteral("—");
    }
    /// m/s² in mg, as `accelcal fit` prints them: 2 decimals below 10 mg, else 1.
    QString mg(double mps2) const
    {
        const double v = mps2 / (1e-3 * g);
        return fixed(v, std::abs(v) < 10.0 ? 2 : 1);
    }
    /// A share in whole percent; "<1 %" for a part that is there but rounds to 0.
    QString percent(double fraction) const
    {
        if (fraction > 0.0 && fraction < 0.005)
            return UncertaintyText::tr("<%1 %").arg(loc.toString(1));
        return UncertaintyText::tr("%1 %").arg(fixed(100.0 * fraction, 0));
    }
};

QString sourceName(UncertaintySource s)
{
    switch (s) {
    case UncertaintySource::Noise:
        return UncertaintyText::tr("sensor noise");
    case UncertaintySource::Fixture:
        return UncertaintyText::tr("fixture placement");
    case UncertaintySource::Caliper:
        return UncertaintyText::tr("caliper");
    case UncertaintySource::Integration:
        return UncertaintyText::tr("slide integration");
    case UncertaintySource::Model:
        return UncertaintyText::tr("model error");
    case UncertaintySource::Excess:
        return UncertaintyText::tr("unexplained scatter (χ²/dof scaling)");
    case UncertaintySource::Parameters:
        break;
    }
    return UncertaintyText::tr("parameters (not split by source)");
}

} // namespace

QString restTemperatureText(const std::optional<TemperatureSpan> &rests, const QLocale &locale)
{
    if (!rests)
        return UncertaintyText::tr("Temperature of the rests used: temperature not recorded (the "
                                   "samples have no temp_c column), so the range of temperature "
                                   "over which U holds is not known.");
    QLocale loc = locale;
    loc.setNumberOptions(loc.numberOptions() | QLocale::OmitGroupSeparator);
    return UncertaintyText::tr("Temperature of the rests used: %1–%2 °C (mean %3 °C); U holds "
                               "over this range.")
        .arg(loc.toString(rests->minC, 'f', 1), loc.toString(rests->maxC, 'f', 1),
             loc.toString(rests->meanC, 'f', 1));
}

QString worstAtOneG(const ExpandedUncertainty &u, int axis, const QLocale &locale)
{
    Fmt f{locale, u.gravity};
    f.loc.setNumberOptions(f.loc.numberOptions() | QLocale::OmitGroupSeparator);
    return u.valid ? f.mg(u.oneG.axis[static_cast<std::size_t>(axis)].worstMps2)
                   : QStringLiteral("—");
}

UncertaintyTable uncertaintyTable(const ExpandedUncertainty &u,
                                  const std::optional<TemperatureSpan> &rests,
                                  const QLocale &locale)
{
    Fmt f{locale, u.gravity};
    f.loc.setNumberOptions(f.loc.numberOptions() | QLocale::OmitGroupSeparator);
    UncertaintyTable t;
    t.temperature = restTemperatureText(rests, locale);
    t.header = QStringList{UncertaintyText::tr("Quantity (mg; budget: % of u_c²)"),
                           QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
    if (!u.valid) {
        t.caption = UncertaintyText::tr("No expanded uncertainty can be stated: %1.")
                        .arg(diagnosisText(u.refusal));
        return t;
    }
    t.valid = true;
    t.caption =
        UncertaintyText::tr(
            "Expanded uncertainty of the calibrated output per fixture axis: U = %1·u_c (GUM, "
            "k = %1, about 95 % coverage), from the parameter covariance and the model error, "
            "worst and RMS over %2 orientations; mg = 10⁻³ g with g = %3 m/s². U covers the "
            "calibration, not the noise of the reading itself. Budget: each source's share of "
            "u_c² at 1 g.")
            .arg(f.loc.toString(u.coverageFactor, 'g', 3), f.loc.toString(u.directions),
                 f.loc.toString(u.gravity, 'f', 5));
    if (!u.exportable)
        t.notValid = UncertaintyText::tr("Not a valid calibration: %1. These figures are for "
                                         "information only.")
                         .arg(QString::fromStdString(u.notExportable));
    std::vector<QStringList> *into = &t.rows;
    auto add = [&](const QString &name, auto cell) {
        QStringList row{name};
        for (std::size_t r = 0; r < 3; ++r)
            row << cell(r);
        into->push_back(row);
    };
    const QString k = f.loc.toString(u.coverageFactor, 'g', 3);
    add(UncertaintyText::tr("U (k = %1) at 1 g, worst").arg(k),
        [&](std::size_t r) { return f.mg(u.oneG.axis[r].worstMps2); });
    add(UncertaintyText::tr("U (k = %1) at 1 g, RMS").arg(k),
        [&](std::size_t r) { return f.mg(u.oneG.axis[r].rmsMps2); });
    const QString range =
        u.sessionRangeMeasured
            ? UncertaintyText::tr("over the session's %1–%2 g")
                  .arg(f.fixed(u.session.minG, 3), f.fixed(u.session.maxG, 3))
            : UncertaintyText::tr("over the session's range (no trial data: 1 g only)");
    add(UncertaintyText::tr("U (k = %1) %2, worst").arg(k, range),
        [&](std::size_t r) { return f.mg(u.session.axis[r].worstMps2); });
    add(UncertaintyText::tr("U (k = %1) %2, RMS").arg(k, range),
        [&](std::size_t r) { return f.mg(u.session.axis[r].rmsMps2); });
    for (UncertaintySource s : statedSources(u)) {
        const auto i = static_cast<std::size_t>(s);
        // The slides' integration error and the χ²/dof scaling only when they are there.
        if (s == UncertaintySource::Integration || s == UncertaintySource::Excess) {
            bool any = false;
            for (std::size_t r = 0; r < 3; ++r)
                any = any || u.oneG.axis[r].budget[i] > 0.0;
            if (!any)
                continue;
        }
        add(UncertaintyText::tr("Budget at 1 g: %1").arg(sourceName(s)),
            [&](std::size_t r) { return f.percent(u.oneG.axis[r].share(s)); });
    }
    into = &t.readingRows;
    add(UncertaintyText::tr("One raw sample's noise, 1σ (not in U)"),
        [&](std::size_t r) { return f.mg(u.sampleNoiseSigma[static_cast<Eigen::Index>(r)]); });
    add(UncertaintyText::tr("U (k = %1) of a single-sample reading, worst").arg(k),
        [&](std::size_t r) { return f.mg(u.sampleExpandedWorst[static_cast<Eigen::Index>(r)]); });
    t.sampleNoise = UncertaintyText::tr(
        "A reading made from one raw sample also carries the sensor's noise, which U leaves "
        "out: how much of it remains depends on the rate and averaging of the readings, not on "
        "the calibration.");
    return t;
}

} // namespace accelcal::ui
