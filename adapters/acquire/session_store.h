#pragma once
/// \file session_store.h
/// The session folder while a calibration runs ("nothing lost"): the samples are
/// streamed into samples.csv by the Recorder (on the acquisition worker), and the manifest
/// session.json is rewritten atomically (QSaveFile) after every change to the trials. A small
/// side file accelcal-gui.json keeps what the manifest format has no place for (the plan, and
/// whether the session was finished). Resuming after a crash keeps every completed trial: the
/// samples recorded so far are copied into a fresh samples.csv and the new stream continues
/// after them on the same clock (Recorder::beginContinuation). QtCore only (the wizard uses it;
/// a headless recorder could); one thread, the one that owns the Recorder's caller.

#include "adapters/acquire/recorder.h"
#include "core/base/input_error.h"
#include "core/model/session.h"

#include <QCoreApplication>
#include <QString>

#include <memory>
#include <optional>

namespace accelcal::acquire {

class SessionStore
{
    Q_DECLARE_TR_FUNCTIONS(accelcal::acquire::SessionStore)

public:
    static QString manifestName() { return QStringLiteral("session.json"); }
    static QString samplesName() { return QStringLiteral("samples.csv"); }
    static QString stateName() { return QStringLiteral("accelcal-gui.json"); }

    /// Starts a new session in `folder` (created if needed; must not hold a session already).
    bool create(const QString &folder, const SessionInfo &info, const QString &planName,
                QString &error);
    /// Reopens the unfinished session in `folder`. Its recording so far is kept (the old file
    /// stays next to it as samples.run-N.csv).
    bool resume(const QString &folder, QString &error);
    /// The reader's error when the last resume() failed on the session's files (its manifest,
    /// its recording), for the GUI to word in the user's language; none otherwise.
    const std::optional<InputError> &inputError() const { return m_inputError; }
    /// True if `folder` holds a session that was not finished (exported).
    static bool isUnfinished(const QString &folder);

    bool isOpen() const { return m_open; }
    const QString &folder() const { return m_folder; }
    QString manifestPath() const;
    QString samplesPath() const;
    const SessionInfo &info() const { return m_info; }
    const QString &planName() const { return m_plan; }
    Recorder *recorder() { return &m_recorder; }

    /// Adds or replaces (same id) a trial, fsyncs the samples and rewrites the manifest.
    bool putTrial(const Trial &trial, QString &error);
    bool removeTrial(const std::string &id, QString &error);
    const Trial *trial(const std::string &id) const;
    /// Marks the session finished (no resume offered any more) and closes the recording.
    bool finish(QString &error);
    /// Closes the recording (the session stays unfinished).
    void close();

private:
    bool writeManifest(QString &error);
    bool writeState(bool finished, QString &error);
    bool openRecorder(QString &error);

    bool m_open = false;
    std::optional<InputError> m_inputError;
    QString m_folder;
    QString m_plan;
    SessionInfo m_info;
    Recorder m_recorder;
};

} // namespace accelcal::acquire
