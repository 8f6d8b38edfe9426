#pragma once
/// \file export_page.h
/// Step 5: the coefficients JSON (format v1), next to the session (manifest + samples) that
/// `accelcal fit` reproduces exactly: the fit shown was computed from those very files.

#include "core/calib/estimator.h"
#include "core/formats/coefficients_json.h"

#include <QWizardPage>

class QLabel;
class QLineEdit;
class QPushButton;

namespace accelcal::ui {

struct WizardContext;

class ExportPage : public QWizardPage
{
    Q_OBJECT
public:
    explicit ExportPage(WizardContext &ctx, QWidget *parent = nullptr);
    void initializePage() override;
    bool validatePage() override;
    bool exportNow(QString &error);
    QLineEdit *path() const { return m_path; }
    bool exported() const { return m_exported; }

private:
    WizardContext &m_ctx;
    QLineEdit *m_path;
    QPushButton *m_export;
    QLabel *m_status;
    bool m_exported = false;
};

} // namespace accelcal::ui
