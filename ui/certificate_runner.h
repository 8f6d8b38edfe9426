#pragma once
/// \file certificate_runner.h
/// The calibration certificate from the GUI: the same PDF as `accelcal report` (ui/report).
/// Threading: start() and the accessors are GUI-thread calls. The slow part, loading the
/// session and refitting it (loadCertificateInput), runs on a worker thread; the PDF is then
/// painted on the GUI thread, because its charts are QGraphicsWidgets (ui/charts). finished()
/// is emitted on the GUI thread once the file is written or the run failed. One run at a time;
/// the destructor waits for the worker and drops the result.

#include "core/nn/mlp.h"
#include "ui/background_job.h"

#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

class QWidget;

namespace accelcal::ui {

struct CertificateInput;

/// What to certify: as `accelcal report manifest --coefficients C [--nn] -o output`.
struct CertificateRequest
{
    QString manifest;     ///< session manifest
    QString coefficients; ///< accelcal-coefficients JSON
    std::optional<nn::Mlp> net;
    QString netName; ///< how the certificate names `net`
    QString output;  ///< the PDF to write
    /// Write it even when it is not a valid calibration (ui::certificateRefusal), marked on its
    /// first line; otherwise such a run fails with the refusal and writes nothing.
    bool force = false;
};

class CertificateRunner : public QObject
{
    Q_OBJECT
public:
    explicit CertificateRunner(QObject *parent = nullptr);

    /// Starts writing `request.output`; false if a run is in progress.
    bool start(const CertificateRequest &request);
    bool isRunning() const { return m_job.isRunning(); }

    /// Of the last finished run: success, and the reason it failed ("where: what").
    bool ok() const { return m_ok; }
    const QString &error() const { return m_error; }
    const QString &output() const { return m_output; }
    double loadSeconds() const { return m_loadSeconds; }
    double writeSeconds() const { return m_writeSeconds; }

Q_SIGNALS:
    void finished();

private:
    void write(const std::shared_ptr<CertificateInput> &in, const QString &loadError);

    BackgroundJob m_job;
    bool m_ok = false;
    QString m_error, m_output;
    double m_loadSeconds = 0.0, m_writeSeconds = 0.0;
};

/// Asks where to write the certificate: a save dialog opening in `folder` (the session's) with
/// "certificate.pdf" suggested. Empty if the user cancels.
QString askCertificateFile(QWidget *parent, const QString &folder);

/// What askCertificateFile() asks instead of the dialog while set: called with the dialog's
/// parent and the suggested path (folder/certificate.pdf), returns the chosen file. For tests:
/// the widget dialog lists its folder asynchronously and reselects its suggestion meanwhile, so a
/// test choosing a file through it races with the listing. Returns the previous chooser;
/// an empty function restores the dialog.
using CertificateFileChooser = std::function<QString(QWidget *parent, const QString &suggested)>;
CertificateFileChooser setCertificateFileChooser(CertificateFileChooser chooser);

} // namespace accelcal::ui
