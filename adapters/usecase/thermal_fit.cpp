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

std::vector<std::string> describeThermalModel(const ThermalModel &m, double gravity)
{
    std::vector<std::string> out;
    out.push_back(strformat("thermal model: order %d about %.2f °C, fitted over %.1f–%.1f °C "
                            "(clamped outside)",
                            m.order(), m.refC, m.minC, m.maxC));
    static const char *const kUnit[3] = {"mg/°C", "mg/°C²", "mg/°C³"};
    static const char *const kPpm[3] = {"ppm/°C", "ppm/°C²", "ppm/°C³"};
    for (int a = 0; a < 3; ++a) {
        std::string line = strformat("  %c offset drift", "xyz"[a]);
        for (int k = 0; k < m.order(); ++k)
            line += strformat("  %+.4g ± %.2g %s", 1e3 * m.offset(a, k) / gravity,
                              1e3 * m.offsetSigma(a, k) / gravity, kUnit[k]);
        if (m.hasSensitivity()) {
            line += ";  sensitivity drift";
            for (int k = 0; k < m.order(); ++k)
                line += strformat("  %+.4g ± %.2g %s", 1e6 * m.sensitivity(a, k),
                                  1e6 * m.sensitivitySigma(a, k), kPpm[k]);
        }
        out.push_back(line);
    }
    return out;
}

} // namespace accelcal
