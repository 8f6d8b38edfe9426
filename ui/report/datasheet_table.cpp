#include "ui/report/datasheet_table.h"

#include "ui/i18n/diagnosis_text.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace accelcal::ui {

namespace {

class DatasheetText
{
    Q_DECLARE_TR_FUNCTIONS(DatasheetText)
};

const char *const kAxis[3] = {"x", "y", "z"};

struct Fmt
{
    QLocale loc; ///< the caller's, without group separators (16384, not 16,384)
    QString num(double v, int digits) const
    {
        return std::isfinite(v) ? loc.toString(v, 'g', digits) : QStringLiteral("—");
    }
    QString fixed(double v, int decimals) const
    {
        return std::isfinite(v) ? loc.toString(v, 'f', decimals) : QStringLiteral("—");
    }
    /// value ± σ, both to the σ's second significant digit (at most `maxDecimals` decimals).
    QString pm(const Figure &f, int maxDecimals) const
    {
        int decimals = maxDecimals;
        if (f.sigma > 0.0 && std::isfinite(f.sigma))
            decimals =
                std::clamp(1 - static_cast<int>(std::floor(std::log10(f.sigma))), 0, maxDecimals);
        const QString text =
            DatasheetText::tr("%1 ± %2").arg(fixed(f.value, decimals), fixed(f.sigma, decimals));
        // Kept left to right in a right-to-left language (else the bidi algorithm orders
        // "−1.35 ± 0.01" and "40.6 ± 2.1" differently): embedded, U+202A … U+202C.
        return loc.textDirection() == Qt::RightToLeft ? QChar(0x202A) + text + QChar(0x202C) : text;
    }
    QString limit(double l, const QString &unit) const
    {
        return DatasheetText::tr("±%1 %2").arg(num(l, 6), unit);
    }
};

} // namespace

DatasheetTable datasheetTable(const DatasheetFigures &d, const QLocale &locale)
{
    Fmt f{locale};
    f.loc.setNumberOptions(f.loc.numberOptions() | QLocale::OmitGroupSeparator);
    DatasheetTable t;
    t.header =
        QStringList{DatasheetText::tr("Figure (± 1σ)"), QStringLiteral("x"), QStringLiteral("y"),
                    QStringLiteral("z"), DatasheetText::tr("Datasheet limit")};
    if (!d.valid) {
        t.caption = DatasheetText::tr("Datasheet figures: not available.");
        t.notes << diagnosisText(d.problem);
        return t;
    }
    const QString part = d.limits ? QString::fromStdString(d.limits->part) : QString();
    t.caption = d.limits ? DatasheetText::tr("Datasheet figures per sensor axis, with the limits "
                                             "of the %1 datasheet. Cross-axis to j: what the axis "
                                             "reads per g along fixture axis j, as a misalignment "
                                             "angle and in % (definitions: docs/physics.md §6).")
                               .arg(part)
                         : DatasheetText::tr("Datasheet figures per sensor axis. Cross-axis to "
                                             "j: what the axis reads per g along fixture axis j, "
                                             "as a misalignment angle and in % (definitions: "
                                             "docs/physics.md §6).");
    const QString outsideMark = DatasheetText::tr("%1 (outside)");
    auto add = [&](const QString &name, auto cell, auto isOutside, const QString &limit) {
        QStringList row{name};
        std::array<bool, 3> out{};
        for (int i = 0; i < 3; ++i) {
            out[static_cast<std::size_t>(i)] = isOutside(i);
            const QString c = cell(i);
            row << (out[static_cast<std::size_t>(i)] ? outsideMark.arg(c) : c);
        }
        row << limit;
        t.rows.push_back(row);
        t.outside.push_back(out);
    };
    auto ax = [&](int i) -> const AxisFigures & { return d.axis[static_cast<std::size_t>(i)]; };
    const DatasheetLimits *l = d.limits ? &*d.limits : nullptr;
    const QString none = QStringLiteral("—");

    add(
        DatasheetText::tr("Sensitivity (LSB/g)"), [&](int i) { return f.pm(ax(i).sensitivity, 3); },
        [](int) { return false; }, none);
    if (d.hasNominal)
        add(
            DatasheetText::tr("Deviation from nominal %1 (%)").arg(f.num(d.nominalScale, 6)),
            [&](int i) { return f.pm(ax(i).deviationPct, 4); },
            [&](int i) { return ax(i).deviationPct.outside; },
            l ? f.limit(100.0 * l->sensitivityTol, QStringLiteral("%")) : none);
    add(
        DatasheetText::tr("Zero-g offset (counts)"),
        [&](int i) { return f.pm(ax(i).offsetCounts, 3); }, [](int) { return false; }, none);
    add(
        DatasheetText::tr("Zero-g offset (mg)"), [&](int i) { return f.pm(ax(i).offsetMg, 3); },
        [&](int i) { return ax(i).offsetMg.outside; },
        l ? DatasheetText::tr("%1, %2, %3 mg")
                .arg(f.limit(l->offsetTolMg.x(), {}).trimmed(),
                     f.limit(l->offsetTolMg.y(), {}).trimmed(),
                     f.limit(l->offsetTolMg.z(), {}).trimmed())
          : none);
    for (int j = 0; j < 3; ++j) {
        // Row j: every sensor axis's cross-axis sensitivity to fixture axis j (mrad, and %).
        auto find = [&](int i) -> int {
            for (int k = 0; k < 2; ++k)
                if (ax(i).crossTo[static_cast<std::size_t>(k)] == j)
                    return k;
            return -1;
        };
        add(
            DatasheetText::tr("Cross-axis to %1: mrad (%)").arg(QLatin1String(kAxis[j])),
            [&](int i) {
                const int k = find(i);
                if (k < 0)
                    return none;
                const auto kk = static_cast<std::size_t>(k);
                return DatasheetText::tr("%1 (%2 %)")
                    .arg(f.pm(ax(i).crossMrad[kk], 4), f.fixed(ax(i).crossPct[kk].value, 3));
            },
            [&](int i) {
                const int k = find(i);
                return k >= 0 && ax(i).crossPct[static_cast<std::size_t>(k)].outside;
            },
            l ? f.limit(100.0 * l->crossAxisTol, QStringLiteral("%")) : none);
    }
    if (d.quadratic)
        add(
            DatasheetText::tr("Nonlinearity (µg/g²)"),
            [&](int i) { return f.pm(ax(i).nonlinearityUgPerG2, 1); },
            [&](int i) { return ax(i).nonlinearityUgPerG2.outside; },
            l && l->quadraticTolPerG > 0.0
                ? f.limit(1e6 * l->quadraticTolPerG, QStringLiteral("µg/g²"))
                : none);
    t.nonOrthogonality =
        DatasheetText::tr("Non-orthogonality (90° minus the angle between two sensor axes): xy %1, "
                          "yz %2, zx %3 mrad.")
            .arg(f.pm(d.nonOrthogonalityMrad[0], 4), f.pm(d.nonOrthogonalityMrad[1], 4),
                 f.pm(d.nonOrthogonalityMrad[2], 4));

    if (!l) {
        t.notes << DatasheetText::tr("The session names no known part (sensor.part), so there "
                                     "are no datasheet limits to compare with.");
        return t;
    }
    QStringList outside;
    for (std::size_t r = 0; r < t.rows.size(); ++r)
        for (int i = 0; i < 3; ++i)
            if (t.outside[r][static_cast<std::size_t>(i)])
                outside
                    << DatasheetText::tr("%1, axis %2").arg(t.rows[r][0], QLatin1String(kAxis[i]));
    if (outside.isEmpty()) {
        t.notes << DatasheetText::tr("Every figure is inside the %1 datasheet's limits.").arg(part);
    } else {
        t.anyOutside = true;
        t.notes << DatasheetText::tr("OUTSIDE THE %1 DATASHEET: %2.")
                       .arg(part, outside.join(QStringLiteral("; ")));
        t.notes << DatasheetText::tr("A part far outside its datasheet usually means a wiring or "
                                     "range-setting mistake.");
    }
    return t;
}

} // namespace accelcal::ui
