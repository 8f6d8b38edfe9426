#include "ui/wizard/fit_runner.h"

#include "adapters/formats/session_json.h"
#include "ui/i18n/diagnosis_text.h"

namespace accelcal::ui {

FitRunner::FitRunner(QObject *parent)
    : QObject(parent), m_job(this), m_outcome(std::make_shared<FitOutcome>())
{
}

void FitRunner::start(const QString &manifest, const SessionFitRequest &request,
                      const std::optional<SessionTarget> &target)
{
    auto outcome = std::make_shared<FitOutcome>();
    m_job.start(
        [outcome, manifest, request, target] {
            try {
                const LoadedSession s = loadSession(manifest);
                static_cast<SessionFitOutcome &>(*outcome) =
                    runSessionFit(s.info, s.samples, manifest.toStdString(), request);
                outcome->coefficients = coefficientsOf(*outcome, s.info);
                if (target)
                    outcome->progress = assessSession(*outcome, s.info, s.samples, *target);
                outcome->loaded = true;
            } catch (const InputError &e) {
                outcome->error = inputErrorText(e);
            }
        },
        [this, outcome](double seconds) {
            outcome->seconds = seconds;
            m_outcome = outcome;
            Q_EMIT finished();
        });
}

} // namespace accelcal::ui
