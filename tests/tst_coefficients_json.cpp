#include "core/formats/coefficients_json.h"
#include "core/formats/fit_coefficients.h"
#include "core/formats/json_util.h"
#include "support/cli_runner.h"

#include <QJsonDocument>

#include <gtest/gtest.h>

using namespace accelcal;

namespace {

CoefficientsFile sample()
{
    CoefficientsFile c;
    c.sensorId = QStringLiteral("MPU6050-0042");
    c.units = QStringLiteral("counts");
    Mat3 T = Mat3::Identity() * 5.9855e-4;
    T(0, 1) = 1.5e-6;
    c.model = SensorModel::fromBlocks(ModelKind::Quadratic, T, Mat3::Constant(1e-12),
                                      Mat3::Constant(-3e-12), Vec3(0.1, -0.2, 0.3));
    c.sigma = Theta::Constant(1e-7);
    c.fit = QJsonObject{{QStringLiteral("method"), QStringLiteral("slide+static")},
                        {QStringLiteral("trials"), 36}};
    c.createdUtc = QStringLiteral("2026-12-12T10:00:00Z");
    c.software = QStringLiteral("accelcal 0.1.0");
    return c;
}

std::string rejection(const QByteArray &json)
{
    const std::string path = test::scratchDir() + "/c.json";
    test::writeText(path, json.toStdString());
    try {
        readCoefficientsFile(QString::fromStdString(path));
    } catch (const InputError &e) {
        std::string m = e.what();
        return m.substr(m.find("c.json"));
    }
    return "(accepted)";
}

} // namespace

TEST(CoefficientsJson, RoundTripsExactlyAndUsesDesignKeys)
{
    const CoefficientsFile c = sample();
    const QJsonObject o = toJson(c);
    for (const char *k : {"format", "version", "sensor", "model", "output", "T", "A", "S", "b",
                          "sigma", "fit", "created_utc", "software"})
        EXPECT_TRUE(o.contains(QLatin1String(k))) << k;
    EXPECT_EQ(o.value(QStringLiteral("T")).toArray()[0].toArray()[1].toDouble(), 1.5e-6);
    const std::string path = test::scratchDir() + "/c.json";
    QString error;
    ASSERT_TRUE(writeCoefficientsFile(QString::fromStdString(path), c, error));
    const CoefficientsFile back = readCoefficientsFile(QString::fromStdString(path));
    EXPECT_EQ(back.model.theta, c.model.theta);
    EXPECT_EQ(*back.sigma, *c.sigma);
    EXPECT_EQ(back.sensorId, c.sensorId);
    EXPECT_EQ(back.model.kind, ModelKind::Quadratic);
}

TEST(CoefficientsJson, RejectsBadFilesNamingThePath)
{
    QJsonObject good = toJson(sample());
    auto with = [&](const char *key, const QJsonValue &v) {
        QJsonObject o = good;
        o[QLatin1String(key)] = v;
        return QJsonDocument(o).toJson();
    };
    EXPECT_EQ(rejection("{\"format\": \"accelcal-coefficients\",\n \"version\": 1,,}"),
              "c.json:2:16: malformed JSON: unterminated object");
    EXPECT_EQ(rejection(with("format", QStringLiteral("other"))),
              "c.json: format: unknown format 'other' (expected 'accelcal-coefficients')");
    EXPECT_EQ(rejection(with("version", 2)),
              "c.json: version: version 2 is newer than this AccelCal understands (up to 1); "
              "update AccelCal");
    EXPECT_EQ(rejection(with("model", QStringLiteral("cubic"))),
              "c.json: model: unknown model 'cubic' (expected linear or quadratic)");
    EXPECT_EQ(rejection(with("b", QJsonArray{1, 2})), "c.json: b: expected 3 numbers, found 2");
    EXPECT_EQ(rejection(with("T", QJsonArray{QJsonArray{1, 0, 0}, QJsonArray{0, 1, 0},
                                             QJsonArray{0, QStringLiteral("x"), 1}})),
              "c.json: T[2][1]: expected a number, found a string");
    EXPECT_EQ(rejection(with(
                  "T", QJsonArray{QJsonArray{0, 0, 0}, QJsonArray{0, 0, 0}, QJsonArray{0, 0, 0}})),
              "c.json: T: T is singular: no sensor can be calibrated with it");
    EXPECT_EQ(rejection("[1,2]"), "c.json: expected a JSON object at the top level");
    QJsonObject lin = good;
    lin[QStringLiteral("model")] = QStringLiteral("linear");
    EXPECT_EQ(rejection(QJsonDocument(lin).toJson()),
              "c.json: A: a linear model must have zero A and S; this file has non-zero terms");
}

TEST(CoefficientsJson, FitOptionsRoundTripAndBadOnesAreNamed)
{
    FitOptions opt;
    opt.model = ModelChoice::Quadratic;
    opt.caliperSigmaMm = 0.5;
    opt.fixturePrecisionDeg = 0.25;
    opt.robust = true;
    NoiseModel noise;
    noise.whiteNoiseDensity = Vec3(6.5, 6.6, 7.0);
    noise.biasInstability = Vec3(1.0, 0.0, 2.0);
    opt.noise = noise;
    QJsonObject fit{{QStringLiteral("options"), fitOptionsJson(opt)},
                    {QStringLiteral("noise_model"), noiseModelJson(noise)}};
    const FitOptions back = fitOptionsFromJson(fit, "c.json");
    EXPECT_EQ(back.model, ModelChoice::Quadratic);
    EXPECT_EQ(back.caliperSigmaMm, 0.5);
    EXPECT_EQ(back.fixturePrecisionDeg, 0.25);
    EXPECT_TRUE(back.robust);
    ASSERT_TRUE(back.noise.has_value());
    EXPECT_EQ(back.noise->whiteNoiseDensity, noise.whiteNoiseDensity);
    EXPECT_EQ(back.noise->biasInstability, noise.biasInstability);

    // A file from before the options were recorded: the defaults (fixture precision estimated).
    const FitOptions none = fitOptionsFromJson(QJsonObject{}, "c.json");
    EXPECT_EQ(none.model, ModelChoice::Auto);
    EXPECT_EQ(none.caliperSigmaMm, FitOptions{}.caliperSigmaMm);
    EXPECT_LT(none.fixturePrecisionDeg, 0.0);
    EXPECT_FALSE(none.noise.has_value());

    const auto message = [](const QJsonObject &f) {
        try {
            fitOptionsFromJson(f, "c.json");
        } catch (const InputError &e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    };
    const auto withOption = [&](const char *key, const QJsonValue &v) {
        QJsonObject o = fitOptionsJson(FitOptions{});
        o[QLatin1String(key)] = v;
        return message(QJsonObject{{QStringLiteral("options"), o}});
    };
    EXPECT_NE(withOption("model", QStringLiteral("cubic")).find("fit.options.model"),
              std::string::npos);
    EXPECT_NE(withOption("caliper_resolution_mm", -1.0).find("fit.options.caliper_resolution_mm"),
              std::string::npos);
    EXPECT_NE(withOption("fixture_precision_deg", 45.0).find("expected a number in (0, 10]"),
              std::string::npos);
    EXPECT_NE(withOption("robust", QStringLiteral("yes")).find("fit.options.robust"),
              std::string::npos);
    EXPECT_NE(message(QJsonObject{{QStringLiteral("options"), 3}}).find("fit.options"),
              std::string::npos);
    QJsonObject badNoise = noiseModelJson(noise);
    badNoise[QStringLiteral("units")] = QStringLiteral("m/s^2");
    EXPECT_NE(message(QJsonObject{{QStringLiteral("noise_model"), badNoise}})
                  .find("c.json: fit.noise_model.units"),
              std::string::npos)
        << message(QJsonObject{{QStringLiteral("noise_model"), badNoise}});
}
