#pragma once
/// \file thermal_page.h
/// "Thermal" page (docs/physics.md §9): the GUI's path to `accelcal thermal-fit`. The user opens
/// the base calibration (coefficients JSON) and a soak recording (samples CSV with temp_c),
/// chooses the order (or cross-validation) and whether to fit the sensitivity drift, fits with
/// the same use case as the command line (adapters/usecase/thermal_fit.h), sees the coefficients ±
/// 1σ in datasheet units or the refusal in words, a chart of each axis's drift against temperature
/// with the fitted curve, and saves the coefficients with their thermal model. Every action has
/// a programmatic twin for tests; failures return false with message().

#include "adapters/usecase/thermal_fit.h"
#include "core/io/samples.h"

#include <QString>
#include <QWidget>

#include <optional>

class QChartView;
class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace accelcal::ui {

class ThermalPage : public QWidget
{
    Q_OBJECT
public:
    explicit ThermalPage(QWidget *parent = nullptr);

    bool loadCoefficients(const QString &fileName);
    bool loadSoak(const QString &fileName);
    /// 0: chosen by cross-validation; 1…3.
    void setOrder(int order);
    void setSensitivity(bool on);
    bool fit();
    bool save(const QString &fileName);

    QString message() const;
    QString resultText() const;
    const std::optional<ThermalFitRun> &run() const { return m_run; }

private:
    void showResult();
    /// The fitted model, one line for the model and one per axis, in the GUI's language.
    static QString modelText(const ThermalModel &m, double gravity);
    void updateButtons();

    QLineEdit *m_coeffsPath = nullptr;
    QLineEdit *m_soakPath = nullptr;
    QComboBox *m_order = nullptr;
    QCheckBox *m_sensitivity = nullptr;
    QPushButton *m_fit = nullptr;
    QPushButton *m_save = nullptr;
    QLabel *m_status = nullptr;
    QLabel *m_result = nullptr;
    QChartView *m_chart = nullptr;

    std::optional<CoefficientsFile> m_base;
    std::optional<SampleSeries> m_soak;
    std::optional<ThermalFitRun> m_run;
    QString m_message;
};

} // namespace accelcal::ui
