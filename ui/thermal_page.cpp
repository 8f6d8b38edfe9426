#include "ui/thermal_page.h"

#include "core/io/samples_csv.h"
#include "core/model/constants.h"
#include "ui/charts/charts.h"
#include "ui/i18n/diagnosis_text.h"
#include "ui/number_text.h"

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QPushButton>
#include <QScatterSeries>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>

namespace accelcal::ui {

namespace {

const QColor kAxisColors[3] = {QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c),
                               QColor(0x1f, 0x77, 0xb4)};

} // namespace

ThermalPage::ThermalPage(QWidget *parent) : QWidget(parent)
{
    m_coeffsPath = new QLineEdit;
    m_coeffsPath->setReadOnly(true);
    m_coeffsPath->setPlaceholderText(tr("the calibration to compensate (coefficients JSON)"));
    m_soakPath = new QLineEdit;
    m_soakPath->setReadOnly(true);
    m_soakPath->setPlaceholderText(
        tr("the sensor lying still while it warms or cools (samples CSV with temp_c)"));
    auto *openCoeffs = new QPushButton(tr("Open &calibration…"));
    auto *openSoak = new QPushButton(tr("Open s&oak…"));
    m_order = new QComboBox;
    m_order->addItem(tr("chosen by cross-validation"), 0);
    for (int k = 1; k <= 3; ++k)
        m_order->addItem(QLocale().toString(k), k);
    m_order->setToolTip(tr("Polynomial order in (T − T_ref); each order needs 5 °C of swing"));
    m_sensitivity = new QCheckBox(tr("also the sensitivity drift (needs each axis up and down)"));
    m_fit = new QPushButton(tr("&Fit"));
    m_save = new QPushButton(tr("&Save coefficients…"));
    m_status = new QLabel;
    m_status->setWordWrap(true);
    m_result = new QLabel;
    m_result->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_result->setFont(QFont(QStringLiteral("monospace")));
    m_result->setWordWrap(true);
    m_chart = new QChartView;
    m_chart->setRenderHint(QPainter::Antialiasing);
    m_chart->setMinimumHeight(260);

    auto *form = new QFormLayout;
    auto *row1 = new QHBoxLayout;
    row1->addWidget(m_coeffsPath, 1);
    row1->addWidget(openCoeffs);
    form->addRow(tr("Calibration"), row1);
    auto *row2 = new QHBoxLayout;
    row2->addWidget(m_soakPath, 1);
    row2->addWidget(openSoak);
    form->addRow(tr("Soak"), row2);
    form->addRow(tr("Order"), m_order);
    form->addRow(QString(), m_sensitivity);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_fit);
    buttons->addWidget(m_save);
    buttons->addStretch();
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(m_status);
    layout->addWidget(m_result);
    layout->addWidget(m_chart, 1);

    connect(openCoeffs, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Calibration"), QString(),
                                                       tr("Coefficients (*.json)"));
        if (!f.isEmpty())
            loadCoefficients(f);
    });
    connect(openSoak, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Soak recording"), QString(),
                                                       tr("Samples (*.csv *.txt)"));
        if (!f.isEmpty())
            loadSoak(f);
    });
    connect(m_fit, &QPushButton::clicked, this, [this] { fit(); });
    connect(m_save, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getSaveFileName(this, tr("Save coefficients"), QString(),
                                                       tr("Coefficients (*.json)"));
        if (!f.isEmpty())
            save(f);
    });
    updateButtons();
}

QString ThermalPage::message() const
{
    return m_message;
}

QString ThermalPage::resultText() const
{
    return m_result->text();
}

void ThermalPage::setOrder(int order)
{
    m_order->setCurrentIndex(std::clamp(order, 0, 3));
}

void ThermalPage::setSensitivity(bool on)
{
    m_sensitivity->setChecked(on);
}

void ThermalPage::updateButtons()
{
    m_fit->setEnabled(m_base && m_soak);
    m_save->setEnabled(m_run && m_run->coefficients);
}

bool ThermalPage::loadCoefficients(const QString &fileName)
{
    try {
        m_base = readCoefficientsFile(fileName);
        // The one policy for a forced file (forcedUse): the window does not use one.
        if (const QString refusal = forcedUse(*m_base, QFileInfo(fileName).fileName(), false);
            !refusal.isEmpty())
            throw InputError(fileName.toStdString(), refusal.toStdString());
    } catch (const InputError &e) {
        m_base.reset();
        m_message = QString::fromStdString(e.what());
        m_status->setText(m_message);
        updateButtons();
        return false;
    }
    m_coeffsPath->setText(fileName);
    m_run.reset();
    m_message = m_base->temperature
                    ? tr("calibrated at %1–%2 °C")
                          .arg(localNumber(m_base->temperature->minC, 'f', 1),
                               localNumber(m_base->temperature->maxC, 'f', 1))
                    : tr("this calibration does not record its temperature: the soak's mean "
                         "becomes the reference");
    m_status->setText(m_message);
    updateButtons();
    return true;
}

bool ThermalPage::loadSoak(const QString &fileName)
{
    try {
        m_soak = readSamplesCsv(fileName.toStdString()).samples;
    } catch (const InputError &e) {
        m_soak.reset();
        m_message = QString::fromStdString(e.what());
        m_status->setText(m_message);
        updateButtons();
        return false;
    }
    m_soakPath->setText(fileName);
    m_run.reset();
    m_message = m_soak->hasTemperature()
                    ? tr("%1 samples with temperature")
                          .arg(localNumber(static_cast<double>(m_soak->size()), 'f', 0))
                    : tr("%1 has no temperature column: record the soak from a sensor that "
                         "reports its temperature")
                          .arg(QFileInfo(fileName).fileName());
    m_status->setText(m_message);
    updateButtons();
    return true;
}

bool ThermalPage::fit()
{
    if (!m_base || !m_soak) {
        m_message = tr("Open a calibration and a soak recording first.");
        m_status->setText(m_message);
        return false;
    }
    ThermalFitOptions opt;
    opt.order = m_order->currentData().toInt();
    opt.sensitivity = m_sensitivity->isChecked();
    QApplication::setOverrideCursor(Qt::WaitCursor);
    m_run = runThermalFit(*m_base, *m_soak, opt);
    QApplication::restoreOverrideCursor();
    showResult();
    updateButtons();
    return m_run->outcome.ok;
}

QString ThermalPage::modelText(const ThermalModel &m, double gravity)
{
    // thermalModelTerms(), which thermal-fit prints, in the GUI's language and digits.
    const auto terms = [](const std::vector<ThermalTerm> &list) {
        QStringList words;
        for (const ThermalTerm &t : list)
            //: one coefficient of the thermal model: %1 its value (signed), %2 its 1σ, %3 its unit
            words << tr("%1 ± %2 %3")
                         .arg((t.value > 0.0 ? QLocale().positiveSign() : QString()) +
                                  localNumber(t.value, 'g', 4),
                              localNumber(t.sigma, 'g', 2), QString::fromUtf8(t.unit));
        return words.join(tr(", ", "between the terms of a drift"));
    };
    QString text = tr("thermal model: order %1 about %2 °C, fitted over %3–%4 °C (clamped "
                      "outside)")
                       .arg(m.order())
                       .arg(localNumber(m.refC, 'f', 2), localNumber(m.minC, 'f', 1),
                            localNumber(m.maxC, 'f', 1)) +
                   QLatin1Char('\n');
    const std::vector<ThermalAxisTerms> axes = thermalModelTerms(m, gravity);
    for (int a = 0; a < 3; ++a) {
        const ThermalAxisTerms &t = axes[static_cast<std::size_t>(a)];
        const QString axis(QLatin1Char("xyz"[a]));
        text += m.hasSensitivity() ? tr("%1: offset drift %2; sensitivity drift %3")
                                         .arg(axis, terms(t.offset), terms(t.sensitivity))
                                   : tr("%1: offset drift %2").arg(axis, terms(t.offset));
        text += QLatin1Char('\n');
    }
    return text;
}

void ThermalPage::showResult()
{
    auto *chart = new QChart;
    localizeNumbers(*chart);
    chart->legend()->setAlignment(Qt::AlignTop);
    m_chart->setChart(chart); // deletes the previous one
    const ThermalFitOutcome &o = m_run->outcome;
    if (!o.ok) {
        m_message = tr("Refused: %1").arg(diagnosisText(o.refusal));
        m_status->setText(
            QStringLiteral("<span style='color:#c0392b'>%1</span>").arg(m_message.toHtmlEscaped()));
        m_result->clear();
        return;
    }
    const double mg = 1e-3 * kStandardGravity;
    QString text;
    for (const Diagnosis &n : o.notes)
        text += diagnosisText(n) + QLatin1Char('\n');
    text += modelText(o.model, kStandardGravity);
    text +=
        tr("drift over the soak (RMS): x %1, y %2, z %3 mg; left after compensation: x %4, "
           "y %5, z %6 mg")
            .arg(localNumber(o.driftRms.x() / mg, 'f', 3), localNumber(o.driftRms.y() / mg, 'f', 3),
                 localNumber(o.driftRms.z() / mg, 'f', 3),
                 localNumber(o.residualRms.x() / mg, 'f', 3),
                 localNumber(o.residualRms.y() / mg, 'f', 3),
                 localNumber(o.residualRms.z() / mg, 'f', 3));
    m_result->setText(text.trimmed());
    m_message = tr("Fitted: order %1 over %2–%3 °C from %4 still stretch(es). Save the "
                   "coefficients to use the compensation.")
                    .arg(o.model.order())
                    .arg(localNumber(o.model.minC, 'f', 1), localNumber(o.model.maxC, 'f', 1))
                    .arg(o.poses);
    m_status->setText(m_message);

    static const char *const kNames[3] = {"x", "y", "z"};
    auto *axisX = new QValueAxis;
    axisX->setTitleText(tr("sensor temperature (°C)"));
    auto *axisY = new QValueAxis;
    axisY->setTitleText(tr("drift of the calibrated output (mg)"));
    chart->addAxis(axisX, Qt::AlignBottom);
    chart->addAxis(axisY, Qt::AlignLeft);
    std::vector<ThermalFitOutcome::Point> pts = o.points;
    std::sort(pts.begin(), pts.end(),
              [](const auto &a, const auto &b) { return a.tempC < b.tempC; });
    double lo = 0.0, hi = 0.0;
    for (int a = 0; a < 3; ++a) {
        auto *dots = new QScatterSeries;
        dots->setName(tr("%1 block means").arg(QLatin1String(kNames[a])));
        dots->setMarkerSize(5.0);
        dots->setColor(kAxisColors[a]);
        dots->setBorderColor(kAxisColors[a]);
        auto *line = new QLineSeries;
        line->setName(tr("%1 fitted").arg(QLatin1String(kNames[a])));
        QPen pen(kAxisColors[a].darker(130));
        pen.setWidthF(2.0);
        line->setPen(pen);
        for (const auto &p : pts) {
            dots->append(p.tempC, p.drift[a] / mg);
            line->append(p.tempC, p.fitted[a] / mg);
            lo = std::min(lo, p.drift[a] / mg);
            hi = std::max(hi, p.drift[a] / mg);
        }
        for (QXYSeries *s : {static_cast<QXYSeries *>(dots), static_cast<QXYSeries *>(line)}) {
            chart->addSeries(s);
            s->attachAxis(axisX);
            s->attachAxis(axisY);
        }
    }
    axisX->setRange(o.model.minC, o.model.maxC);
    const double pad = 0.05 * std::max(hi - lo, 0.1);
    axisY->setRange(lo - pad, hi + pad);
    axisX->applyNiceNumbers();
    axisY->applyNiceNumbers();
}

bool ThermalPage::save(const QString &fileName)
{
    if (!m_run || !m_run->coefficients) {
        m_message = tr("Nothing to save: fit first.");
        return false;
    }
    QString error;
    if (!writeCoefficientsFile(fileName, *m_run->coefficients, error)) {
        m_message = error;
        m_status->setText(m_message);
        return false;
    }
    m_message = tr("Saved %1").arg(fileName);
    m_status->setText(m_message);
    return true;
}

} // namespace accelcal::ui
