#include "adapters/usecase/thermal_fit.h"

#include "adapters/formats/fit_coefficients.h"
#include "core/base/strformat.h"

#include <QJsonObject>

#include <cmath>

namespace accelcal {

ThermalFitRun runThermalFit(const CoefficientsFile &base, const SampleSeries &soak,
                            ThermalFitOptions options)
{
    ThermalFitRun run;
    if (!std::isfinite(options.refC) && base.temperature) {
        options.refC = base.temperature->meanC;
        run.notes.push_back({DiagnosisCode::ThermalNoteReferenceFromBase,
                             {DiagnosisArg::number(options.refC, 'f', 2)},
                             {}});
    } else if (!std::isfinite(options.refC)) {
        run.notes.push_back({DiagnosisCode::ThermalNoteReferenceSoakMean, {}, {}});
    }
    run.outcome = fitThermal(base.model, soak, options);
    if (!run.outcome.ok)
        return run;
    CoefficientsFile c = base;
    c.thermal = run.outcome.model;
    QJsonObject fit = c.fit;
    fit[QStringLiteral("thermal_fit")] = QJsonObject{
        {QStringLiteral("poses"), run.outcome.poses},
        {QStringLiteral("blocks"), static_cast<double>(run.outcome.blocks)},
        {QStringLiteral("swing_c"), run.outcome.swingC},
        {QStringLiteral("chi2_per_dof"), run.outcome.chi2PerDof},
        {QStringLiteral("order_chosen_by"),
         options.order > 0 ? QStringLiteral("user") : QStringLiteral("cross-validation")}};
    c.fit = fit;
    stampCoefficients(c);
    run.coefficients = c;
    return run;
}

std::vector<ThermalAxisTerms> thermalModelTerms(const ThermalModel &m, double gravity)
{
    static const char *const kUnit[3] = {"mg/°C", "mg/°C²", "mg/°C³"};
    static const char *const kPpm[3] = {"ppm/°C", "ppm/°C²", "ppm/°C³"};
    std::vector<ThermalAxisTerms> out(3);
    for (int a = 0; a < 3; ++a) {
        ThermalAxisTerms &t = out[static_cast<std::size_t>(a)];
        for (int k = 0; k < m.order(); ++k) {
            t.offset.push_back(
                {1e3 * m.offset(a, k) / gravity, 1e3 * m.offsetSigma(a, k) / gravity, kUnit[k]});
            if (m.hasSensitivity())
                t.sensitivity.push_back(
                    {1e6 * m.sensitivity(a, k), 1e6 * m.sensitivitySigma(a, k), kPpm[k]});
        }
    }
    return out;
}

std::vector<std::string> describeThermalModel(const ThermalModel &m, double gravity)
{
    std::vector<std::string> out;
    out.push_back(strformat("thermal model: order %d about %.2f °C, fitted over %.1f–%.1f °C "
                            "(clamped outside)",
                            m.order(), m.refC, m.minC, m.maxC));
    const std::vector<ThermalAxisTerms> terms = thermalModelTerms(m, gravity);
    for (int a = 0; a < 3; ++a) {
        const ThermalAxisTerms &t = terms[static_cast<std::size_t>(a)];
        std::string line = strformat("  %c offset drift", "xyz"[a]);
        for (const ThermalTerm &term : t.offset)
            line += strformat("  %+.4g ± %.2g %s", term.value, term.sigma, term.unit);
        if (m.hasSensitivity()) {
            line += ";  sensitivity drift";
            for (const ThermalTerm &term : t.sensitivity)
                line += strformat("  %+.4g ± %.2g %s", term.value, term.sigma, term.unit);
        }
        out.push_back(line);
    }
    return out;
}

} // namespace accelcal
