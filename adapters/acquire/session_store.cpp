#include "adapters/acquire/session_store.h"

#include "accelcal_version.h"
#include "adapters/formats/json_util.h"
#include "adapters/formats/session_json.h"
#include "core/io/samples_csv.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>

namespace accelcal::acquire {

namespace {

QJsonObject readState(const QString &folder)
{
    QFile f(QDir(folder).filePath(SessionStore::stateName()));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

} // namespace

QString SessionStore::manifestPath() const
{
    return QDir(m_folder).filePath(manifestName());
}

QString SessionStore::samplesPath() const
{
    return QDir(m_folder).filePath(samplesName());
}

bool SessionStore::isUnfinished(const QString &folder)
{
    if (folder.isEmpty() || !QFile::exists(QDir(folder).filePath(manifestName())))
        return false;
    const QJsonObject state = readState(folder);
    return !state.value(QStringLiteral("finished")).toBool(false);
}

bool SessionStore::create(const QString &folder, const SessionInfo &info, const QString &planName,
                          QString &error)
{
    close();
    if (!QDir().mkpath(folder)) {
        error = tr("%1: cannot create the session folder").arg(folder);
        return false;
    }
    if (QFile::exists(QDir(folder).filePath(manifestName()))) {
        error = tr("%1 already holds a session; choose an empty folder or resume it").arg(folder);
        return false;
    }
    m_folder = QDir(folder).absolutePath();
    m_info = info;
    m_info.samples = samplesName().toStdString();
    m_info.trials.clear();
    m_plan = planName;
    if (!openRecorder(error))
        return false;
    m_open = true;
    return writeState(false, error) && writeManifest(error);
}

bool SessionStore::resume(const QString &folder, QString &error)
{
    close();
    m_inputError.reset();
    m_folder = QDir(folder).absolutePath();
    try {
        m_info = readSessionFile(manifestPath());
    } catch (const InputError &e) {
        error = QString::fromStdString(e.what());
        m_inputError = e;
        return false;
    }
    m_plan =
        readState(m_folder).value(QStringLiteral("plan")).toString(QStringLiteral("recommended"));
    // Keep the previous recording next to the new one, then copy it into the new file.
    SampleSeries old;
    const QString samples = samplesPath();
    if (QFile::exists(samples)) {
        int run = 1;
        QString keep;
        do
            keep = QDir(m_folder).filePath(QStringLiteral("samples.run-%1.csv").arg(run++));
        while (QFile::exists(keep));
        if (!QFile::rename(samples, keep)) {
            error = tr("%1: cannot move the previous recording aside").arg(samples);
            return false;
        }
        try {
            old = readSamplesCsv(keep.toStdString()).samples;
        } catch (const InputError &e) {
            error = QString::fromStdString(e.what());
            m_inputError = e;
            return false;
        }
    }
    m_info.samples = samplesName().toStdString();
    if (!openRecorder(error))
        return false;
    std::vector<parse::Sample> batch;
    batch.reserve(old.size());
    std::size_t gap = 0;
    std::sort(old.gaps.begin(), old.gaps.end());
    for (std::size_t i = 0; i < old.size(); ++i) {
        parse::Sample s;
        s.t = old.t[i];
        s.e = old.e[i];
        if (old.hasTemperature())
            s.temp = old.temp[i];
        while (gap < old.gaps.size() && old.gaps[gap] < s.t) {
            if (i > 0)
                s.gap = parse::GapReason::Interval;
            ++gap;
        }
        batch.push_back(s);
    }
    m_recorder.append(batch.data(), batch.size());
    if (!m_recorder.sync()) {
        error = QString::fromStdString(m_recorder.errorText());
        return false;
    }
    m_recorder.beginContinuation();
    m_open = true;
    return writeManifest(error);
}

bool SessionStore::openRecorder(QString &error)
{
    std::string why;
    if (!m_recorder.open(samplesPath().toStdString(), why,
                         {ACCELCAL_SOFTWARE " session " + m_info.sensorId})) {
        error = QString::fromStdString(why);
        return false;
    }
    return true;
}

bool SessionStore::putTrial(const Trial &trial, QString &error)
{
    auto it = std::find_if(m_info.trials.begin(), m_info.trials.end(),
                           [&](const Trial &t) { return t.id == trial.id; });
    if (it != m_info.trials.end())
        *it = trial;
    else
        m_info.trials.push_back(trial);
    // The samples first, so the manifest never names a window the disk does not hold.
    if (!m_recorder.sync()) {
        error = QString::fromStdString(m_recorder.errorText());
        return false;
    }
    return writeManifest(error);
}

bool SessionStore::removeTrial(const std::string &id, QString &error)
{
    m_info.trials.erase(std::remove_if(m_info.trials.begin(), m_info.trials.end(),
                                       [&](const Trial &t) { return t.id == id; }),
                        m_info.trials.end());
    return writeManifest(error);
}

const Trial *SessionStore::trial(const std::string &id) const
{
    for (const Trial &t : m_info.trials)
        if (t.id == id)
            return &t;
    return nullptr;
}

bool SessionStore::finish(QString &error)
{
    m_recorder.sync();
    if (!writeManifest(error) || !writeState(true, error))
        return false;
    return true;
}

void SessionStore::close()
{
    if (m_recorder.isOpen())
        m_recorder.close();
    m_open = false;
}

bool SessionStore::writeManifest(QString &error)
{
    return writeSessionFile(manifestPath(), m_info, error);
}

bool SessionStore::writeState(bool finished, QString &error)
{
    const QJsonObject o{{QStringLiteral("plan"), m_plan}, {QStringLiteral("finished"), finished}};
    return json::writeObjectFile(QDir(m_folder).filePath(stateName()), o, error);
}

} // namespace accelcal::acquire
