#include "ui/wizard/export_page.h"

#include "ui/wizard/calibration_wizard.h"

#include "core/formats/fit_coefficients.h"

#include <QDateTime>
#include <QDir>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>

namespace accelcal::ui {

ExportPage::ExportPage(WizardContext &ctx, QWidget *parent) : QWizardPage(parent), m_ctx(ctx)
{
    setTitle(tr("Export"));
    setSubTitle(tr("Write the coefficients. The session folder already holds the manifest and "
                   "the samples."));
    m_path = new QLineEdit;
    m_path->setToolTip(tr("Where to write the coefficients JSON (format v1)"));
    m_export = new QPushButton(tr("&Export coefficients"));
    m_export->setToolTip(tr("Write the file now (Finish does it too)"));
    m_status = new QLabel;
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *form = new QFormLayout(this);
    form->addRow(tr("&Coefficients file"), m_path);
    form->addRow(QString(), m_export);
    form->addRow(m_status);
    connect(m_export, &QPushButton::clicked, this, [this] {
        QString error;
        exportNow(error);
    });
    setButtonText(QWizard::FinishButton, tr("&Finish"));
}

void ExportPage::initializePage()
{
    m_exported = false;
    m_path->setText(QDir(m_ctx.store.folder()).filePath(QStringLiteral("coefficients.json")));
    m_status->setText(tr("Session: %1\nTo reproduce the fit from the files: accelcal fit \"%1\" -o "
                         "coefficients.json")
                          .arg(m_ctx.store.manifestPath()));
}

bool ExportPage::exportNow(QString &error)
{
    if (!m_ctx.fit || !m_ctx.fit->determined) {
        error = tr("there is no determined fit to export");
        m_status->setText(error);
        return false;
    }
    const CoefficientsFile c = coefficientsFromFit(*m_ctx.fit, m_ctx.store.info());
    if (!writeCoefficientsFile(m_path->text(), c, error) || !m_ctx.store.finish(error)) {
        m_status->setText(tr("Export failed: %1").arg(error));
        return false;
    }
    m_ctx.settings->remove(QStringLiteral("session/open"));
    m_exported = true;
    m_status->setText(tr("Written %1.\nThe session %2 is complete; `accelcal fit` on it gives "
                         "the same coefficients.")
                          .arg(m_path->text(), m_ctx.store.manifestPath()));
    return true;
}

bool ExportPage::validatePage()
{
    QString error;
    return m_exported || exportNow(error);
}

} // namespace accelcal::ui
