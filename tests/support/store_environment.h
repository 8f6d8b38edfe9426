#pragma once
// ACCELCAL_STORE pointed at a folder of the test's for the scope of one case, so that what it
// exports goes to a calibration store of its own.

#include <QByteArray>
#include <QString>
#include <QtGlobal>

namespace accelcal::test {

/// ACCELCAL_STORE set for the scope, then as it was.
struct StoreEnvironment
{
    explicit StoreEnvironment(const QString &dir)
        : saved(qgetenv("ACCELCAL_STORE")), wasSet(qEnvironmentVariableIsSet("ACCELCAL_STORE"))
    {
        qputenv("ACCELCAL_STORE", dir.toLocal8Bit());
    }
    ~StoreEnvironment()
    {
        if (wasSet)
            qputenv("ACCELCAL_STORE", saved);
        else
            qunsetenv("ACCELCAL_STORE");
    }
    QByteArray saved;
    bool wasSet;
};

} // namespace accelcal::test
