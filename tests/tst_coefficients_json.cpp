#include "adapters/formats/coefficients_json.h"
#include "adapters/formats/fit_coefficients.h"
#include "adapters/formats/json_util.h"
#include "support/cli_runner.h"
#include "support/verb_inputs.h"

#include <QJsonDocument>

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_coefficients_json {

using namespace accelcal;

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
              "c.json: T: T is singular or nearly so (singular values 0 and 0, a ratio of 0): its "
              "rows are not three independent sensing axes");
    // Two equal rows of a normal scale (det ≈ 1e-29 where a real one is ≈ 1e-10): singular too.
    const double k = 9.80665 / 16384.0;
    EXPECT_NE(rejection(with("T", QJsonArray{QJsonArray{k, 0, 0}, QJsonArray{k, 0, 0},
                                             QJsonArray{0, 0, k}}))
                  .find("c.json: T: T is singular or nearly so"),
              std::string::npos);
    // A scale no sensor has: 1e308 per raw unit overflows any output (export-c wrote -nan).
    EXPECT_NE(rejection(with("T", QJsonArray{QJsonArray{1e308, 0, 0}, QJsonArray{0, 1e308, 0},
                                             QJsonArray{0, 0, 1e308}}))
                  .find("c.json: T: T's scale (1e+308 to 1e+308 m/s² per raw unit) is that of no "
                        "sensor"),
              std::string::npos);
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

TEST(CoefficientsJson, TemperatureAndThermalModelRoundTripAndBadOnesAreNamed)
{
    CoefficientsFile c = sample();
    c.temperature = TemperatureSpan{24.25, 26.5, 25.125};
    c.temperatureRecorded = true;
    ThermalModel m;
    m.refC = 25.125;
    m.minC = 15.5;
    m.maxC = 44.25;
    m.offset.resize(3, 2);
    m.offset << 1e-3, 2e-5, -3e-3, 0.0, 4e-4, -1e-6;
    m.offsetSigma = m.offset.cwiseAbs() * 0.05;
    m.sensitivity.resize(3, 2);
    m.sensitivity << 2e-4, 0, -1e-4, 0, 5e-5, 1e-7;
    m.sensitivitySigma = m.sensitivity.cwiseAbs() * 0.1;
    c.thermal = m;
    const std::string path = test::scratchDir() + "/c.json";
    QString error;
    ASSERT_TRUE(writeCoefficientsFile(QString::fromStdString(path), c, error));
    const CoefficientsFile back = readCoefficientsFile(QString::fromStdString(path));
    ASSERT_TRUE(back.temperature && back.thermal);
    EXPECT_EQ(back.temperature->minC, 24.25);
    EXPECT_EQ(back.temperature->meanC, 25.125);
    EXPECT_EQ(back.thermal->offset, m.offset);
    EXPECT_EQ(back.thermal->sensitivitySigma, m.sensitivitySigma);
    EXPECT_EQ(back.thermal->maxC, 44.25);
    // The range it holds over is the thermal model's; calibrate() compensates with it.
    EXPECT_EQ(back.validRange()->minC, 15.5);
    const Vec3 e(100, -200, 16384);
    EXPECT_EQ(back.calibrate(e, 30.0), m.compensate(c.model.apply(e), 30.0));
    EXPECT_EQ(back.calibrate(e, std::nan("")), c.model.apply(e));

    // "Not recorded" survives a round trip too, and a file from before has neither.
    CoefficientsFile none = sample();
    none.temperatureRecorded = true;
    const QJsonObject notRecorded{{QStringLiteral("recorded"), false}};
    EXPECT_EQ(toJson(none).value(QStringLiteral("temperature")).toObject(), notRecorded);
    EXPECT_FALSE(toJson(sample()).contains(QStringLiteral("temperature")));

    QJsonObject good = toJson(c);
    auto withThermal = [&](const char *key, const QJsonValue &v) {
        QJsonObject o = good;
        QJsonObject t = o.value(QStringLiteral("thermal")).toObject();
        t[QLatin1String(key)] = v;
        o[QStringLiteral("thermal")] = t;
        return QJsonDocument(o).toJson();
    };
    EXPECT_EQ(rejection(withThermal("order", 4)),
              "c.json: thermal.order: the order must be 1, 2 or 3");
    EXPECT_EQ(rejection(withThermal("offset_mps2", QJsonArray{QJsonArray{1, 2}, QJsonArray{1, 2}})),
              "c.json: thermal.offset_mps2: expected 3 rows (x, y, z), found 2");
    EXPECT_EQ(rejection(withThermal("offset_mps2",
                                    QJsonArray{QJsonArray{1, 2}, QJsonArray{1}, QJsonArray{1, 2}})),
              "c.json: thermal.offset_mps2[1]: expected an array of 2 coefficients (one per "
              "power of ΔT, the order)");
    EXPECT_EQ(rejection(withThermal("min_c", 50)), "c.json: thermal.min_c: min_c is above max_c");
    EXPECT_EQ(rejection(withThermal("max_c", 900)),
              "c.json: thermal: temperatures must lie within -60…150 °C");
    EXPECT_EQ(rejection(withThermal("sensitivity", QJsonArray{QJsonArray{-0.1, 0}, QJsonArray{0, 0},
                                                              QJsonArray{0, 0}})),
              "c.json: thermal.sensitivity: the sensitivity drift reaches 96 % at 15.5 °C: MEMS "
              "parts drift by a few % over their whole range, and a reader refuses more than 10 %");
    // ×3 at the top of the range (it used to pass: only "by half" downwards was checked).
    EXPECT_NE(rejection(withThermal("sensitivity", QJsonArray{QJsonArray{0.1, 0}, QJsonArray{0, 0},
                                                              QJsonArray{0, 0}}))
                  .find("c.json: thermal.sensitivity: the sensitivity drift reaches"),
              std::string::npos);
    QJsonObject yes = good;
    yes[QStringLiteral("temperature")] =
        QJsonObject{{QStringLiteral("recorded"), QStringLiteral("yes")}};
    EXPECT_EQ(rejection(QJsonDocument(yes).toJson()),
              "c.json: temperature.recorded: expected true or false, found a string");
    QJsonObject hot = good;
    hot[QStringLiteral("temperature")] = QJsonObject{{QStringLiteral("min_c"), 30},
                                                     {QStringLiteral("max_c"), 20},
                                                     {QStringLiteral("mean_c"), 25}};
    EXPECT_EQ(rejection(QJsonDocument(hot).toJson()),
              "c.json: temperature: expected min_c ≤ mean_c ≤ max_c within -60…150 °C");
}

/// c.json of the shared inputs with `edit` applied, written as `name`.
std::string editedCoefficients(const std::string &name,
                               const std::function<void(QJsonObject &)> &edit)
{
    const std::string d = test::inputs().dir;
    QJsonObject o = json::readObjectFile(QString::fromStdString(d + "/c.json"));
    edit(o);
    const std::string path = d + "/" + name;
    QString error;
    EXPECT_TRUE(json::writeObjectFile(QString::fromStdString(path), o, error))
        << error.toStdString();
    return path;
}

/// Every verb that reads coefficients, with C where they go.
std::vector<std::vector<std::string>> coefficientReaders(const std::string &out)
{
    const std::string d = test::inputs().dir;
    return {
        {"apply", "C", d + "/T/samples.csv", "-o", out + "/f.csv"},
        {"export-c", "C", "-o", out + "/c.h"},
        {"verify", d + "/T/session.json", "--coefficients", "C"},
        {"report", d + "/T/session.json", "--coefficients", "C", "-o", out + "/r.pdf"},
        {"noise", d + "/W/soak.csv", "--coefficients", "C"},
        {"thermal-fit", "C", d + "/W/soak.csv", "-o", out + "/t.json"},
    };
}

test::CliResult runWith(std::vector<std::string> args, const std::string &c,
                        const std::vector<std::string> &extra = {})
{
    for (std::string &a : args)
        if (a == "C")
            a = c;
    args.insert(args.end(), extra.begin(), extra.end());
    return test::runCli(args);
}

TEST(CoefficientsCli, EveryVerbRefusesWhatTheValidatorRefusesWithTheSameWords)
{
    const QJsonArray sameRows{QJsonArray{6e-4, 0, 0}, QJsonArray{6e-4, 0, 0},
                              QJsonArray{0, 0, 6e-4}};
    const std::vector<std::pair<std::string, std::string>> bad = {
        {editedCoefficients("singular.json",
                            [&](QJsonObject &o) { o[QStringLiteral("T")] = sameRows; }),
         "singular.json: T: T is singular or nearly so"},
        {editedCoefficients("huge.json",
                            [](QJsonObject &o) {
                                o[QStringLiteral("T")] =
                                    QJsonArray{QJsonArray{1e308, 0, 0}, QJsonArray{0, 1e308, 0},
                                               QJsonArray{0, 0, 1e308}};
                            }),
         "huge.json: T: T's scale (1e+308 to 1e+308 m/s² per raw unit) is that of no sensor"},
        {editedCoefficients("thermal3.json",
                            [](QJsonObject &o) {
                                const QJsonArray zero{QJsonArray{0}, QJsonArray{0}, QJsonArray{0}};
                                o[QStringLiteral("thermal")] =
                                    QJsonObject{{QStringLiteral("reference_c"), 25},
                                                {QStringLiteral("min_c"), 15},
                                                {QStringLiteral("max_c"), 45},
                                                {QStringLiteral("order"), 1},
                                                {QStringLiteral("offset_mps2"), zero},
                                                {QStringLiteral("offset_sigma_mps2"), zero},
                                                {QStringLiteral("sensitivity"),
                                                 QJsonArray{QJsonArray{0.1}, QJsonArray{0},
                                                            QJsonArray{-0.025}}},
                                                {QStringLiteral("sensitivity_sigma"), zero}};
                            }),
         "thermal3.json: thermal.sensitivity: the sensitivity drift reaches 100 % at 15.0 °C"},
    };
    const std::string out = test::scratchDir() + "/out";
    std::filesystem::create_directories(out);
    for (const auto &[file, message] : bad)
        for (const auto &verb : coefficientReaders(out)) {
            SCOPED_TRACE(verb.front() + " " + file);
            const test::CliResult r = runWith(verb, file);
            EXPECT_EQ(r.exitCode, 2) << r.err;
            EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
            EXPECT_EQ(r.out, "");
        }
    EXPECT_TRUE(std::filesystem::is_empty(out));
}

TEST(CoefficientsCli, AForcedFileIsRefusedByEveryVerbUnlessForcedAndThenEachUseWarns)
{
    const std::string forced = editedCoefficients("forced.json", [](QJsonObject &o) {
        o[QStringLiteral("forced")] = QStringLiteral("the test says so");
    });
    const std::string out = test::scratchDir() + "/out";
    std::filesystem::create_directories(out);
    for (const auto &verb : coefficientReaders(out)) {
        SCOPED_TRACE(verb.front());
        const test::CliResult refused = runWith(verb, forced);
        EXPECT_EQ(refused.exitCode, 3) << refused.err;
        EXPECT_NE(refused.err.find("accelcal " + verb.front() +
                                   ": refused: not a valid calibration: forced.json was exported "
                                   "with --force although it is not a valid calibration: the test "
                                   "says so (nothing was written; give --force to use it anyway)"),
                  std::string::npos)
            << refused.err;
        EXPECT_TRUE(std::filesystem::is_empty(out));
        const test::CliResult used = runWith(verb, forced, {"--force"});
        EXPECT_NE(
            used.err.find("warning: NOT A VALID CALIBRATION: exported with --force although "
                          "the test says so (from forced.json); what is made with it says so"),
            std::string::npos)
            << used.err;
        if (verb.front() == "thermal-fit")
            continue; // whether the soak supports a drift fit is another question
        EXPECT_EQ(used.exitCode, 0) << used.err;
        std::filesystem::remove_all(out);
        std::filesystem::create_directories(out);
    }
}

} // namespace tst_coefficients_json
