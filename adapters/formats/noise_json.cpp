#include "adapters/formats/noise_json.h"

#include "adapters/formats/json_util.h"

#include <cmath>

namespace accelcal {

namespace {

Vec3 requireTerm(const QJsonObject &o, const QString &key, const json::Path &p, bool positive)
{
    const Vec3 v = json::requireVec3(o, key, p);
    for (int i = 0; i < 3; ++i) {
        const double x = v[i];
        const bool ok = std::isfinite(x) && (positive ? x > 0.0 : x >= 0.0) && x < 1e12;
        if (!ok)
            p.key(key).index(i).fail(
                std::string(positive ? "expected a positive number" : "expected a number ≥ 0") +
                ", found " + std::to_string(x));
    }
    return v;
}

NoiseModel termsAt(const QJsonObject &o, const json::Path &p)
{
    const QString units = json::requireString(o, QStringLiteral("units"), p);
    if (units != QLatin1String("raw units"))
        p.key(QStringLiteral("units"))
            .fail("the estimators need the noise in raw units, found " +
                  quoteInput(units.toStdString()) + " (run accelcal noise without --coefficients)");
    NoiseModel m;
    m.whiteNoiseDensity = requireTerm(o, QStringLiteral("white_noise_density"), p, true);
    m.biasInstability = requireTerm(o, QStringLiteral("bias_instability"), p, false);
    return m;
}

} // namespace

NoiseModel noiseModelFromJson(const QJsonObject &o, const std::string &fileName)
{
    const json::Path p(fileName);
    json::checkFormat(o, QStringLiteral("accelcal-noise"), 1, p);
    return termsAt(o, p);
}

NoiseModel noiseTermsFromJson(const QJsonObject &o, const std::string &fileName,
                              const std::string &path)
{
    return termsAt(o, json::Path(fileName, path));
}

NoiseModel readNoiseModelFile(const QString &fileName)
{
    return noiseModelFromJson(json::readObjectFile(fileName), fileName.toStdString());
}

NoiseFile readNoiseFile(const QString &fileName)
{
    const QJsonObject o = json::readObjectFile(fileName);
    const std::string name = fileName.toStdString();
    NoiseFile f;
    f.model = noiseModelFromJson(o, name);
    f.samplePeriodS = json::requireNumber(o, QStringLiteral("sample_period_s"), json::Path(name));
    if (!(f.samplePeriodS > 0.0) || !std::isfinite(f.samplePeriodS))
        json::Path(name).key(QStringLiteral("sample_period_s")).fail("expected a positive period");
    return f;
}

} // namespace accelcal
