#include "ui/certificate_runner.h"

#include "core/base/input_error.h"
#include "ui/report/certificate.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileDialog>

namespace accelcal::ui {

CertificateRunner::CertificateRunner(QObject *parent) : QObject(parent), m_job(this) {}

bool CertificateRunner::start(const CertificateRequest &request)
{
    if (isRunning())
        return false;
    m_output = request.output;
    auto input = std::make_shared<CertificateInput>();
    auto error = std::make_shared<QString>();
    return m_job.start(
        [request, input, error] {
            try {
                *input =
                    loadCertificateInput(request.manifest, request.coefficients,
                                         request.net ? &*request.net : nullptr, request.netName);
                input->force = request.force;
            } catch (const std::exception &e) { // InputError, or bad_alloc on a huge file
                *error = QString::fromStdString(e.what());
            }
        },
        [this, input, error](double seconds) {
            m_loadSeconds = seconds;
            write(input, *error);
        });
}

void CertificateRunner::write(const std::shared_ptr<CertificateInput> &in, const QString &loadError)
{
    QElapsedTimer clock;
    clock.start();
    m_error = loadError;
    m_ok = loadError.isEmpty() && writeCertificatePdf(*in, m_output, m_error);
    m_writeSeconds = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    Q_EMIT finished();
}

namespace {

CertificateFileChooser &fileChooser()
{
    static CertificateFileChooser chooser;
    return chooser;
}

} // namespace

CertificateFileChooser setCertificateFileChooser(CertificateFileChooser chooser)
{
    std::swap(fileChooser(), chooser);
    return chooser;
}

QString askCertificateFile(QWidget *parent, const QString &folder)
{
    const QString suggested = QDir(folder).filePath(QStringLiteral("certificate.pdf"));
    if (fileChooser())
        return fileChooser()(parent, suggested);
    return QFileDialog::getSaveFileName(parent, CertificateRunner::tr("Calibration certificate"),
                                        suggested, CertificateRunner::tr("PDF (*.pdf)"));
}

} // namespace accelcal::ui
