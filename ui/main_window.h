#pragma once
/// \file main_window.h
/// The application window: the connection panel (dock), a fault banner, the pages (tabs; the
/// live monitor first) and the status bar (samples/s, bytes/s against the link limit, bad
/// lines, gaps, the recording file). Adding a page is one line: addPage(widget, title).
/// The calibration wizard opens in its own window so the live view stays visible.
/// File → Calibration certificate writes the PDF of `accelcal report` for what is in view: on
/// the table verification tab, its session, slide calibration and network; elsewhere, the
/// wizard's session (from its Export page, or the last one it exported).

#include "adapters/acquire/sample_source.h"

#include <QMainWindow>

#include <functional>

class QAction;
class QLabel;
class QSettings;
class QTabWidget;
class QPushButton;

namespace accelcal::ui {

class Acquisition;
class CalibrationWizard;
class CertificateRunner;
struct CertificateRequest;
class TablePage;
class ConnectionPanel;
class LiveChart;

class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    /// `settings` is not owned (tests pass their own ini file).
    explicit MainWindow(QSettings *settings, QWidget *parent = nullptr);
    ~MainWindow() override;

    /// Adds a page (tab) to the window; returns its index.
    int addPage(QWidget *page, const QString &title);

    /// Connects the source the panel describes; false with a message in the banner.
    bool connectSource();
    void disconnectSource();

    /// Opens the wizard (a new session), or returns the open one.
    CalibrationWizard *openWizard();
    /// If the last session was not finished, asks `ask` (default: a dialog) whether to resume
    /// it, and if so opens the wizard on it. Returns the wizard or nullptr.
    CalibrationWizard *offerResume(const std::function<bool(const QString &folder)> &ask = {});

    Acquisition *acquisition() const { return m_acq; }
    ConnectionPanel *connectionPanel() const { return m_panel; }
    /// Empty while the source keeps at least half of what it delivers; otherwise why not and
    /// what to change (shown in the status bar, as `accelcal record` says it).
    QString keptTooFewMessage(const acquire::SourceHealth &h) const;
    LiveChart *liveChart() const { return m_chart; }
    CalibrationWizard *wizard() const { return m_wizard; }
    QLabel *banner() const { return m_banner; }
    /// The status-bar text, all fields joined (for tests).
    QString statusText() const;

    /// Loads coefficients for the calibrated view. False with `error`.
    bool loadCoefficients(const QString &fileName, QString &error);

    /// File → Calibration certificate: asks where (the session folder first) and writes it off
    /// the GUI thread; the path goes to the status bar, a failure to a message box. False if
    /// nothing was started (nothing to certify: said in a message box; dialog cancelled).
    bool writeCertificate();
    QAction *certificateAction() const { return m_certificateAction; }
    TablePage *tablePage() const { return m_tablePage; }
    QTabWidget *tabs() const { return m_tabs; }

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void buildStatusBar();
    void buildActions();
    void updateStatus();
    void showFault(const QString &message);
    void onState();
    bool certificateRequest(CertificateRequest &request, QString &why) const;
    void certificateDone();

    QSettings *m_settings;
    Acquisition *m_acq;
    ConnectionPanel *m_panel;
    LiveChart *m_chart;
    QTabWidget *m_tabs;
    QLabel *m_banner;
    QLabel *m_state = nullptr, *m_rate = nullptr, *m_bytes = nullptr, *m_bad = nullptr,
           *m_gaps = nullptr, *m_recording = nullptr;
    TablePage *m_tablePage;
    CalibrationWizard *m_wizard = nullptr;
    QAction *m_certificateAction = nullptr;
    CertificateRunner *m_certificate;
    QString m_exportedManifest, m_exportedCoefficients; ///< the wizard's last export
    bool m_faultShown = false;
};

} // namespace accelcal::ui
