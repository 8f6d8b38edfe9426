#include "app/sim_part_options.h"

#include "core/sim/sensor_presets.h"

namespace accelcal::cli {

QList<QCommandLineOption> simPartOptions()
{
    return {
        {QStringLiteral("sensor"),
         QStringLiteral("Sensor part, from its datasheet: %1 (default mpu6050).")
             .arg(QString::fromStdString(sim::sensorPresetNames())),
         QStringLiteral("NAME")},
        {QStringLiteral("operator"),
         QStringLiteral("How the slides are performed: %1 (default gentle: smooth slides of "
                        "50-300 mm in 0.8-3 s; plan: the plan's own slides, exactly integrable).")
             .arg(QString::fromStdString(sim::operatorNames())),
         QStringLiteral("NAME")},
    };
}

bool readSimPart(const QCommandLineParser &p, double rateHz, SimPart &out, QString &error)
{
    const QString sensor = p.value(QStringLiteral("sensor")).isEmpty()
                               ? QStringLiteral("mpu6050")
                               : p.value(QStringLiteral("sensor"));
    sim::SensorPreset preset;
    if (!sim::sensorPreset(sensor.toStdString(), preset)) {
        error = QStringLiteral("unknown sensor '%1' (expected %2)")
                    .arg(sensor, QString::fromStdString(sim::sensorPresetNames()));
        return false;
    }
    out.sensor = preset.name;
    out.truth = sim::presetTruth(preset, rateHz);
    out.op = sim::OperatorKind::Gentle;
    const QString name = p.value(QStringLiteral("operator"));
    if (!name.isEmpty() && !sim::operatorByName(name.toStdString(), out.op)) {
        error = QStringLiteral("unknown operator '%1' (expected %2)")
                    .arg(name, QString::fromStdString(sim::operatorNames()));
        return false;
    }
    return true;
}

} // namespace accelcal::cli
