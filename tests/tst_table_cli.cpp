// accelcal simulate --table, train-nn and verify driven through the CLI the way a user runs
// them: the targets on the simulated campaign, the --json keys, and bad input refused.
#include "adapters/formats/mlp_json.h"
#include "support/cli_runner.h"
#include "support/coefficients_files.h"
#include "support/pdf_text.h"
#include "support/shared_folder.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>

#include <gtest/gtest.h>

#include <filesystem>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_table_cli {

using namespace accelcal;
using test::runCli;

namespace fs = std::filesystem;

/// One campaign shared by every test (simulating it is the slow part); tests copy it to modify.
const std::string &campaign()
{
    static const std::string dir =
        test::sharedFolder("table_cli_campaign", [](const std::string &d) {
            const test::CliResult r =
                runCli({"simulate", "--out", d, "--seed", "4", "--table", "--noise", "4"});
            EXPECT_EQ(r.exitCode, 0) << r.err;
            // The slide calibration of the same sensor, from the session's rail trials.
            const test::CliResult f = runCli({"fit", d + "/session.json", "-o", d + "/slide.json"});
            EXPECT_EQ(f.exitCode, 0) << f.err;
            return r.exitCode == 0 && f.exitCode == 0;
        });
    return dir;
}

std::string copyCampaign()
{
    const std::string d = test::scratchDir() + "/campaign";
    fs::copy(campaign(), d, fs::copy_options::recursive);
    return d;
}

/// A small network keeps the tests of the command's mechanics fast.
test::CliResult trainSmall(const std::string &session, const std::string &out,
                           const std::string &seed = "3", const std::string &epochs = "60")
{
    return runCli({"train-nn", session, "-o", out, "--hidden", "10,10", "--epochs", epochs,
                   "--max-samples", "1500", "--seed", seed, "--quiet"});
}

QJsonObject parseObject(const std::string &text)
{
    QJsonParseError e;
    const QJsonDocument d = QJsonDocument::fromJson(QByteArray::fromStdString(text), &e);
    EXPECT_EQ(e.error, QJsonParseError::NoError) << text;
    return d.object();
}

TEST(TableCli, SimulateWritesReferencesAndManifestSections)
{
    const std::string d = campaign();
    for (const char *f : {"samples.csv", "session.json", "truth.json", "table_reference.csv",
                          "verification_reference.csv"})
        EXPECT_TRUE(fs::exists(d + "/" + f)) << f;
    const QJsonObject s = parseObject(test::readText(d + "/session.json"));
    const QJsonObject table = s[QStringLiteral("table")].toObject();
    EXPECT_EQ(table[QStringLiteral("reference")].toString(), QStringLiteral("table_reference.csv"));
    EXPECT_EQ(table[QStringLiteral("experiments")].toArray().size(), 24);
    const QJsonObject ver = s[QStringLiteral("verification")].toObject();
    EXPECT_GT(ver[QStringLiteral("t_end")].toDouble() - ver[QStringLiteral("t_begin")].toDouble(),
              29.0);
    EXPECT_NE(test::readText(d + "/table_reference.csv").find("\nt,fx,fy,fz\n"), std::string::npos);
}

TEST(TableCli, AnMlpThatDoesNotBeatTheSlideCalibrationOnHeldOutPairsIsNotWritten)
{
    const std::string d = campaign();
    const std::string dir = test::scratchDir();
    const auto train = [&](const std::string &hidden, const std::string &epochs,
                           std::vector<std::string> extra) {
        std::vector<std::string> a = {
            "train-nn", d + "/session.json", "--hidden", hidden, "--epochs", epochs, "--seed", "3",
            "--quiet"};
        a.insert(a.end(), extra.begin(), extra.end());
        return runCli(a);
    };
    // Three units of a plain network trained for two epochs are far worse than the session's
    // own slide calibration: the network is not written, and the command says why with both
    // models' numbers.
    const std::string worse = dir + "/worse.json";
    const test::CliResult r =
        train("3", "2", {"--kind", "plain", "--coefficients", d + "/slide.json", "-o", worse});
    EXPECT_EQ(r.exitCode, 3) << r.out << r.err;
    EXPECT_NE(r.err.find("held-out validation pairs the MSE is x "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(" (m/s²)² for the plain MLP and x "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(" for the 30-parameter model: the MLP does not beat the 30-parameter "
                         "model on held-out data: not written (--force writes it)"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(worse));
    const test::CliResult forced = train(
        "3", "2", {"--kind", "plain", "--coefficients", d + "/slide.json", "--force", "-o", worse});
    EXPECT_EQ(forced.exitCode, 0) << forced.err;
    EXPECT_NE(forced.out.find("; the plain MLP written because of --force"), std::string::npos)
        << forced.out;
    EXPECT_TRUE(fs::exists(worse));
    // A trained network beats another sensor's calibration (tens of mg off here): then it is
    // the better model and is written.
    const std::string other = dir + "/other";
    ASSERT_EQ(runCli({"simulate", "--out", other, "--seed", "9", "--plan", "faces"}).exitCode, 0);
    const test::CliResult o =
        runCli({"fit", other + "/session.json", "--no-history", "-o", other + "/c.json"});
    ASSERT_EQ(o.exitCode, 0) << o.err;
    const std::string better = dir + "/better.json";
    const test::CliResult b = train(
        "6,6", "30", {"--coefficients", other + "/c.json", "--max-samples", "300", "-o", better});
    EXPECT_EQ(b.exitCode, 0) << b.err;
    EXPECT_NE(b.out.find(" MLP beats the 30-parameter model on every axis and is chosen"),
              std::string::npos)
        << b.out;
    EXPECT_TRUE(fs::exists(better));
}

TEST(TableCli, SlideCalibrationAndMlpMeetTheTargets)
{
    const std::string d = campaign();
    const std::string nn = test::scratchDir() + "/nn.json";
    // The default network (3-10-10-3 on averaged pairs, weight decay ρ = 1e-5, as train-nn ships
    // them) on a third of the default pairs: the targets hold for what a user trains, at a
    // test's cost.
    const test::CliResult t = runCli({"train-nn", d + "/session.json", "-o", nn, "--max-samples",
                                      "300", "--epochs", "150", "--quiet"});
    ASSERT_EQ(t.exitCode, 0) << t.err;
    EXPECT_NE(t.out.find("averaged pairs, 183 weights"), std::string::npos) << t.out;
    for (const char *split : {"train:", "validation:", "test:"})
        EXPECT_NE(t.out.find(split), std::string::npos) << t.out;
    const test::CliResult v = runCli(
        {"verify", d + "/session.json", "--coefficients", d + "/slide.json", "--nn", nn, "--json"});
    ASSERT_EQ(v.exitCode, 0) << v.err;
    const QJsonObject c = parseObject(v.out).value(QStringLiteral("comparisons")).toObject();
    ASSERT_EQ(c.size(), 3);
    const double paper[3] = {0.00145, 0.00576, 0.0315}; // Table 1, (m/s²)²
    for (const char *name : {"slide_vs_reference", "mlp_vs_reference"}) {
        const QJsonObject m = c[QLatin1String(name)].toObject();
        for (const char *key : {"mse", "rms", "r", "r_overall"})
            EXPECT_TRUE(m.contains(QLatin1String(key))) << name << " " << key;
        EXPECT_GE(m[QStringLiteral("r_overall")].toDouble(), 0.999) << name;
        for (int k = 0; k < 3; ++k) {
            const double mse = m[QStringLiteral("mse")].toArray()[k].toDouble();
            EXPECT_LT(mse, paper[k] / 10.0) << name << " axis " << k;
            EXPECT_NEAR(m[QStringLiteral("rms")].toArray()[k].toDouble(), std::sqrt(mse), 1e-12);
            EXPECT_GE(m[QStringLiteral("r")].toArray()[k].toDouble(), 0.999) << name << k;
        }
    }
    EXPECT_TRUE(c.contains(QStringLiteral("slide_vs_mlp")));
    // Without --nn only the slide comparison; the text table names it too.
    const test::CliResult v1 =
        runCli({"verify", d + "/session.json", "--coefficients", d + "/slide.json", "--json"});
    ASSERT_EQ(v1.exitCode, 0) << v1.err;
    EXPECT_EQ(parseObject(v1.out).value(QStringLiteral("comparisons")).toObject().keys(),
              QStringList{QStringLiteral("slide_vs_reference")});
    EXPECT_FALSE(parseObject(v1.out).contains(QStringLiteral("recommended"))); // one model only
    const test::CliResult v2 =
        runCli({"verify", d + "/session.json", "--coefficients", d + "/truth.json", "--nn", nn});
    EXPECT_NE(v2.out.find("mlp_vs_reference"), std::string::npos);
    // Against the true coefficients (no calibration error at all) the network cannot be the
    // better model on every axis: the slide model is recommended, with the MLP's count.
    EXPECT_NE(v2.out.find("recommended: the slide calibration (30 parameters): the MLP's MSE above "
                          "the noise floor is at or below it on "),
              std::string::npos)
        << v2.out;
}

TEST(TableCli, OnAPartBeyondTheModelTheChosenMlpIsRecommendedWithItsUncertainty)
{
    // An MPU-6050 whose whole datasheet nonlinearity is a cubic term (physics.md eq. 1.1),
    // quiet enough (20 counts) that a test's few pairs resolve it: the slide calibration cannot
    // follow it, train-nn (auto) keeps a network that beats it, and verify recommends that
    // network, naming its kind and both models' U.
    const std::string d = test::scratchDir() + "/cubic";
    const test::CliResult sim = runCli({"simulate", "--out", d, "--seed", "6", "--table", "--noise",
                                        "20", "--cubic-fraction", "1"});
    ASSERT_EQ(sim.exitCode, 0) << sim.err;
    EXPECT_NE(sim.out.find("truth: a cubic term of "), std::string::npos) << sim.out;
    const QJsonObject cubic = parseObject(test::readText(d + "/truth.json"))
                                  .value(QStringLiteral("fit"))
                                  .toObject()
                                  .value(QStringLiteral("cubic"))
                                  .toObject();
    ASSERT_EQ(cubic.value(QStringLiteral("c_mps2_per_g3")).toArray().size(), 3);
    EXPECT_NEAR(std::abs(cubic.value(QStringLiteral("c_mps2_per_g3")).toArray()[0].toDouble()),
                4.0 * 0.005 * 9.80665 / 4.0, 1e-9); // 4·N·g/F², N = 0.5 % of ±2 g
    ASSERT_EQ(runCli({"fit", d + "/session.json", "--no-history", "-o", d + "/c.json"}).exitCode,
              0);
    // A residual network needs the calibration it corrects.
    const test::CliResult bare =
        runCli({"train-nn", d + "/session.json", "--kind", "residual", "-o", d + "/r.json"});
    EXPECT_EQ(bare.exitCode, 2);
    EXPECT_NE(bare.err.find("--kind residual needs --coefficients C.json"), std::string::npos)
        << bare.err;
    const std::string nn = d + "/nn.json";
    const test::CliResult t = runCli({"train-nn", d + "/session.json", "--coefficients",
                                      d + "/c.json", "--max-samples", "300", "-o", nn});
    ASSERT_EQ(t.exitCode, 0) << t.out << t.err;
    // Its progress: each candidate's epochs, then eq. 3.5's five trainings without a fold.
    for (const char *line : {"training the residual MLP\n", "training the plain MLP\n",
                             "uncertainty: training without held-out block fold 1 of 5\n",
                             "uncertainty: training without held-out block fold 5 of 5\n"})
        EXPECT_NE(t.out.find(line), std::string::npos) << line << "\n" << t.out;
    for (const char *line :
         {"residual MLP: lm on ", "plain MLP: lm on ",
          "test split, 41 pairs: MSE above the noise floor", "  30-parameter model ",
          " beats the 30-parameter model on every "
          "axis and is chosen",
          "'s output (k = 2, physics.md eq. 3.4, 3.5, from ",
          "the 30-parameter calibration's U (worst at 1 g): x "})
        EXPECT_NE(t.out.find(line), std::string::npos) << line << "\n" << t.out;
    const MlpFile f = readMlpFile(QString::fromStdString(nn));
    ASSERT_TRUE(f.net.uncertainty.has_value());
    const test::CliResult v = runCli(
        {"verify", d + "/session.json", "--coefficients", d + "/c.json", "--nn", nn, "--json"});
    ASSERT_EQ(v.exitCode, 0) << v.err;
    const QJsonObject o = parseObject(v.out);
    EXPECT_EQ(o.value(QStringLiteral("recommended")).toString(), QStringLiteral("mlp"));
    const QJsonObject mlp = o.value(QStringLiteral("mlp")).toObject();
    EXPECT_EQ(mlp.value(QStringLiteral("kind")).toString(),
              f.net.residual() ? QStringLiteral("residual") : QStringLiteral("plain"));
    if (f.net.residual()) {
        EXPECT_EQ(mlp.value(QStringLiteral("base")).toObject().value(QStringLiteral("file")),
                  QStringLiteral("c.json"));
        EXPECT_TRUE(mlp.value(QStringLiteral("base"))
                        .toObject()
                        .value(QStringLiteral("same_as_coefficients"))
                        .toBool());
    }
    const QJsonArray U = mlp.value(QStringLiteral("uncertainty"))
                             .toObject()
                             .value(QStringLiteral("expanded_mps2"))
                             .toArray();
    const QJsonArray slideU = o.value(QStringLiteral("slide_uncertainty"))
                                  .toObject()
                                  .value(QStringLiteral("worst_1g_mps2"))
                                  .toArray();
    ASSERT_EQ(U.size(), 3);
    ASSERT_EQ(slideU.size(), 3);
    const QJsonObject c = o.value(QStringLiteral("comparisons")).toObject();
    for (int k = 0; k < 3; ++k) {
        EXPECT_DOUBLE_EQ(U[k].toDouble(), f.net.uncertainty->expanded(k));
        EXPECT_GT(slideU[k].toDouble(), 0.0);
        // Strictly better above the noise floor on every axis of the verification run.
        EXPECT_LT(c[QStringLiteral("mlp_vs_reference")]
                      .toObject()[QStringLiteral("mse_minus_floor")]
                      .toArray()[k]
                      .toDouble(),
                  c[QStringLiteral("slide_vs_reference")]
                      .toObject()[QStringLiteral("mse_minus_floor")]
                      .toArray()[k]
                      .toDouble())
            << k;
    }
    const test::CliResult text =
        runCli({"verify", d + "/session.json", "--coefficients", d + "/c.json", "--nn", nn});
    EXPECT_NE(text.out.find("expanded uncertainty (k = 2) of the MLP's output: x "),
              std::string::npos)
        << text.out;
    EXPECT_NE(text.out.find("expanded uncertainty (k = 2) of the slide calibration: x "),
              std::string::npos);
    // The certificate's "Recommended model" paragraph: the same choice, with both Us.
    const std::string pdf = d + "/certificate.pdf";
    const test::CliResult rep = runCli({"report", d + "/session.json", "--coefficients",
                                        d + "/c.json", "--nn", nn, "-o", pdf, "--lang", "en"});
    ASSERT_EQ(rep.exitCode, 0) << rep.err;
    const QString cert = test::pdfText(pdf).simplified();
    const QLocale en(QLocale::English);
    const auto three = [&](double ux, double uy, double uz) {
        return QStringLiteral("%1, %2, %3")
            .arg(en.toString(ux, 'g', 2), en.toString(uy, 'g', 2), en.toString(uz, 'g', 2));
    };
    const Eigen::VectorXd &u = f.net.uncertainty->expanded;
    EXPECT_TRUE(test::pdfHas(cert, QStringLiteral("Recommended model: the MLP.")))
        << cert.toStdString();
    EXPECT_TRUE(test::pdfHas(
        cert, QStringLiteral("Its expanded uncertainty (k = 2) is %1 m/s² on x, y, z, from %2 "
                             "held-out table pairs with their noise removed.")
                  .arg(three(u(0), u(1), u(2)))
                  .arg(en.toString(f.net.uncertainty->pairs))))
        << cert.toStdString();
    EXPECT_TRUE(test::pdfHas(cert, QStringLiteral("The slide calibration's is ")));
    EXPECT_EQ(test::pdfHas(cert, QStringLiteral("It is a residual network: it corrects the "
                                                "30-parameter calibration it was trained on.")),
              f.net.residual());
}

TEST(TableCli, TrainingIsDeterministicPerSeed)
{
    const std::string d = campaign(), dir = test::scratchDir();
    // Each training is six (eq. 3.5's five without a fold): a small one, on few pairs.
    const auto train = [&](const char *out, const char *seed) {
        return runCli({"train-nn", d + "/session.json", "-o", dir + "/" + out, "--hidden", "4",
                       "--epochs", "8", "--max-samples", "300", "--seed", seed, "--quiet"});
    };
    ASSERT_EQ(train("a.json", "3").exitCode, 0);
    ASSERT_EQ(train("b.json", "3").exitCode, 0);
    ASSERT_EQ(train("c.json", "4").exitCode, 0);
    const auto layers = [&](const char *f) -> QJsonValue {
        return parseObject(test::readText(dir + "/" + f)).value(QStringLiteral("layers"));
    };
    EXPECT_EQ(layers("a.json"), layers("b.json"));
    EXPECT_NE(layers("a.json"), layers("c.json"));
}

TEST(TableCli, BadOptionsAreRefused)
{
    const std::string s = campaign() + "/session.json", nn = test::scratchDir() + "/nn.json";
    struct Case
    {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases{
        {{"train-nn", s, "-o", nn, "--hidden", "50,0"}, "--hidden '50,0' must be"},
        {{"train-nn", s, "-o", nn, "--trainer", "adam"}, "--trainer 'adam' must be lm or gdm"},
        {{"train-nn", s, "-o", nn, "--epochs", "-3"}, "--epochs '-3' must be a whole number"},
        {{"train-nn", s, "-o", nn, "--regularization", "1"}, "--regularization '1' must be"},
        {{"train-nn", s, "-o", nn, "--learning-rate", "0"},
         "--learning-rate '0' must be a number above 0 and below 1000"},
        {{"train-nn", s, "-o", nn, "--momentum", "1"},
         "--momentum '1' must be a number from 0 to below 1"},
        {{"train-nn", s, "-o", nn, "--regularization", "-0.5"},
         "--regularization '-0.5' must be a number from 0 to below 1"},
        {{"train-nn", s, "-o", nn, "--regularization", "nan"}, "--regularization 'nan' must be"},
        {{"train-nn", s}, "-o NN.json is required"},
        {{"train-nn", "-o", nn}, "expected one SESSION.json"},
        {{"verify", s}, "--coefficients C.json is required"},
        {{"verify", s, "--coefficients", s}, "format"},
    };
    for (const Case &c : cases) {
        const test::CliResult r = runCli(c.args);
        EXPECT_EQ(r.exitCode, 2) << c.message;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(nn));
    }
}

TEST(TableCli, BrokenTableDataIsRefusedWithWhereAndWhat)
{
    const std::string d = copyCampaign(), nn = d + "/nn.json";
    // A torn line in the middle of the reference: named with file and line.
    std::string ref = test::readText(d + "/table_reference.csv");
    const std::size_t line5 = ref.find('\n', ref.find("\nt,fx,fy,fz\n") + 12 + 200);
    ref.insert(line5 + 1, "12.5,0.1,\n");
    test::writeText(d + "/table_reference.csv", ref);
    test::CliResult r = trainSmall(d + "/session.json", nn);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("table_reference.csv:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(nn));
    // Missing reference file.
    fs::remove(d + "/table_reference.csv");
    r = trainSmall(d + "/session.json", nn);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("table_reference.csv"), std::string::npos) << r.err;
    // Garbage bytes as the verification reference.
    test::writeText(d + "/verification_reference.csv", std::string("\x7f\x45\x4c\x46\x02\x01", 6));
    r = runCli({"verify", d + "/session.json", "--coefficients", d + "/truth.json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("verification_reference.csv"), std::string::npos) << r.err;
}

TEST(TableCli, SessionWithoutTableSectionsIsRefused)
{
    const std::string d = test::scratchDir() + "/plain";
    ASSERT_EQ(runCli({"simulate", "--out", d, "--plan", "faces"}).exitCode, 0);
    test::CliResult r = trainSmall(d + "/session.json", d + "/nn.json");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("the session has no table experiments"), std::string::npos) << r.err;
    r = runCli({"verify", d + "/session.json", "--coefficients", d + "/truth.json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("the session has no verification run"), std::string::npos) << r.err;
}

TEST(TableCli, NetworkFilesThatCannotCalibrateAreRefused)
{
    const std::string d = campaign(), dir = test::scratchDir();
    MlpFile f;
    f.net = nn::Mlp(2, {3}, 3);
    f.net.initialise(1);
    QString error;
    ASSERT_TRUE(writeMlpFile(QString::fromStdString(dir + "/two.json"), f, error));
    test::CliResult r = runCli({"verify", d + "/session.json", "--coefficients", d + "/truth.json",
                                "--nn", dir + "/two.json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("the network maps 2 inputs to 3 outputs"), std::string::npos) << r.err;
    test::writeText(dir + "/cut.json", "{\"format\": \"accelcal-mlp\", \"version\": 1, \"arch");
    r = runCli({"verify", d + "/session.json", "--coefficients", d + "/truth.json", "--nn",
                dir + "/cut.json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("cut.json:1:"), std::string::npos) << r.err;
}

TEST(TableCli, VerifyReportsTheNoiseFloorOfAnMpu6050ClassSensor)
{
    // 65 counts at 16384 LSB/g is the MPU-6050's 4 mg rms: the floor alone is ≈ 1.5e-3 (m/s²)²,
    // as large as the paper's x-axis MSE. The true calibration is compared, so the fit's own
    // accuracy at that noise does not enter: its MSE is the floor, MSE − floor is 0 within σ.
    const std::string d = test::scratchDir() + "/noisy";
    const test::CliResult s =
        runCli({"simulate", "--out", d, "--seed", "4", "--table", "--noise", "65"});
    ASSERT_EQ(s.exitCode, 0) << s.err;
    const test::CliResult v =
        runCli({"verify", d + "/session.json", "--coefficients", d + "/truth.json", "--json"});
    ASSERT_EQ(v.exitCode, 0) << v.err;
    const QJsonObject o = parseObject(v.out);
    const QJsonObject noise = o[QStringLiteral("noise")].toObject();
    EXPECT_TRUE(noise[QStringLiteral("source")].toString().contains(QStringLiteral("static")));
    EXPECT_GE(noise[QStringLiteral("rest_windows")].toInt(), 2);
    const QJsonObject m = o[QStringLiteral("comparisons")]
                              .toObject()[QStringLiteral("slide_vs_reference")]
                              .toObject();
    const double analytic = std::pow(9.80665 / 16384.0 * 65.0, 2); // (g/scale·σ_raw)²
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(noise[QStringLiteral("raw_sigma")].toArray()[k].toDouble(), 65.0, 4.0) << k;
        const double floor = m[QStringLiteral("noise_floor")].toArray()[k].toDouble();
        // Within the sensor's sensitivity tolerance (±3 %, squared) and the estimate's scatter.
        EXPECT_NEAR(floor, analytic, 0.12 * analytic) << k;
        const double mse = m[QStringLiteral("mse")].toArray()[k].toDouble();
        const double excess = m[QStringLiteral("mse_minus_floor")].toArray()[k].toDouble();
        const double sigma = m[QStringLiteral("mse_minus_floor_sigma")].toArray()[k].toDouble();
        EXPECT_NEAR(excess, mse - floor, 1e-12);
        EXPECT_GT(sigma, 0.0);
        EXPECT_LT(std::abs(excess), 4.0 * sigma) << k << ": the true calibration has no error";
    }
    // The text table prints it next to the MSE, with the rests it came from.
    const test::CliResult t =
        runCli({"verify", d + "/session.json", "--coefficients", d + "/truth.json"});
    ASSERT_EQ(t.exitCode, 0) << t.err;
    EXPECT_NE(t.out.find("noise floor: raw noise σ x, y, z ="), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("MSE − floor"), std::string::npos) << t.out;
    // A noise model instead of the rests: the floor follows its density (N_d·√fs = 65 counts).
    test::writeText(d + "/noise.json",
                    "{\"format\": \"accelcal-noise\", \"version\": 1, \"units\": \"raw units\", "
                    "\"white_noise_density\": [6.5, 6.5, 6.5], \"bias_instability\": [0, 0, 0]}");
    const test::CliResult n = runCli({"verify", d + "/session.json", "--coefficients",
                                      d + "/truth.json", "--noise", d + "/noise.json", "--json"});
    ASSERT_EQ(n.exitCode, 0) << n.err;
    const QJsonObject on = parseObject(n.out);
    EXPECT_TRUE(
        on[QStringLiteral("noise")].toObject()[QStringLiteral("source")].toString().contains(
            QStringLiteral("noise.json")));
    const QJsonArray fl = on[QStringLiteral("comparisons")]
                              .toObject()[QStringLiteral("slide_vs_reference")]
                              .toObject()[QStringLiteral("noise_floor")]
                              .toArray();
    ASSERT_EQ(fl.size(), 3);
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(fl[k].toDouble(), analytic, 0.08 * analytic) << k;

    // Without static trials the table's tilt holds are the rests; without those either, the
    // comparison stands, with a note on stderr and no floor fields (never a null).
    QJsonObject manifest = parseObject(test::readText(d + "/session.json"));
    QJsonArray slides;
    for (const QJsonValue &trial : manifest[QStringLiteral("trials")].toArray())
        if (trial.toObject()[QStringLiteral("kind")].toString() != QLatin1String("static"))
            slides.append(trial);
    manifest[QStringLiteral("trials")] = slides;
    test::writeText(d + "/holds.json", QJsonDocument(manifest).toJson().toStdString());
    const test::CliResult h =
        runCli({"verify", d + "/holds.json", "--coefficients", d + "/truth.json", "--json"});
    ASSERT_EQ(h.exitCode, 0) << h.err;
    const QJsonObject oh = parseObject(h.out);
    EXPECT_TRUE(
        oh[QStringLiteral("noise")].toObject()[QStringLiteral("source")].toString().contains(
            QStringLiteral("table tilt holds")));
    EXPECT_EQ(oh[QStringLiteral("noise")].toObject()[QStringLiteral("rest_windows")].toInt(), 6);
    const QJsonArray fh = oh[QStringLiteral("comparisons")]
                              .toObject()[QStringLiteral("slide_vs_reference")]
                              .toObject()[QStringLiteral("noise_floor")]
                              .toArray();
    ASSERT_EQ(fh.size(), 3);
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(fh[k].toDouble(), analytic, 0.12 * analytic) << k;
    manifest.remove(QStringLiteral("table"));
    test::writeText(d + "/none.json", QJsonDocument(manifest).toJson().toStdString());
    const test::CliResult none =
        runCli({"verify", d + "/none.json", "--coefficients", d + "/truth.json", "--json"});
    ASSERT_EQ(none.exitCode, 0) << none.err;
    EXPECT_NE(none.err.find("no noise floor: "), std::string::npos) << none.err;
    EXPECT_NE(none.err.find("the noise floor needs rests"), std::string::npos) << none.err;
    const QJsonObject on2 = parseObject(none.out);
    EXPECT_FALSE(on2.contains(QStringLiteral("noise")));
    EXPECT_FALSE(on2[QStringLiteral("comparisons")]
                     .toObject()[QStringLiteral("slide_vs_reference")]
                     .toObject()
                     .contains(QStringLiteral("noise_floor")));
    EXPECT_EQ(none.out.find("null"), std::string::npos) << none.out;
    // The CSV of a run without a noise estimate: the id, the metrics, and six empty floor cells.
    ASSERT_EQ(runCli({"verify", d + "/none.json", "--coefficients", d + "/truth.json", "--csv",
                      d + "/none.csv"})
                  .exitCode,
              0);
    const std::string csv = test::readText(d + "/none.csv");
    const std::size_t line2 = csv.find('\n') + 1;
    EXPECT_EQ(csv.compare(line2, 19, "slide_vs_reference,"), 0) << csv;
    EXPECT_EQ(csv.substr(csv.size() - 10), ",,,,,,,,,\n") << csv; // 9 floor columns, all empty
}

TEST(TableCli, VerifyCsvToAPlaceThatCannotBeWrittenIsAClearFailureAndKeepsTheOldFile)
{
    const std::string d = copyCampaign();
    // A directory where the file belongs, and a folder that does not exist.
    std::filesystem::create_directory(d + "/table.csv");
    test::CliResult r = runCli({"verify", d + "/session.json", "--coefficients", d + "/truth.json",
                                "--csv", d + "/table.csv"});
    EXPECT_EQ(r.exitCode, 2); // refused before any work: the user named a folder
    EXPECT_NE(r.err.find("accelcal verify: " + d + "/table.csv"), std::string::npos) << r.err;
    r = runCli({"verify", d + "/session.json", "--coefficients", d + "/truth.json", "--csv",
                d + "/missing/table.csv"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(d + "/missing/table.csv"), std::string::npos) << r.err;
    // An old file stays whole when the new one cannot be written (here: the comparison is
    // refused before anything is written).
    test::writeText(d + "/old.csv", "old\n");
    const std::string bad = test::writeOverflowingCoefficients(d + "/overflow.json");
    r = runCli({"verify", d + "/session.json", "--coefficients", bad, "--csv", d + "/old.csv"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(test::readText(d + "/old.csv"), "old\n");
}

TEST(TableCli, VerifyRefusesCoefficientsWhoseComparisonIsNotFinite)
{
    // Coefficients that overflow this sensor's output: the MSE, RMS and floor were printed as
    // inf and nan (null in the JSON).
    const std::string d = copyCampaign();
    const std::string bad = test::writeOverflowingCoefficients(d + "/overflow.json");
    for (const bool json : {false, true}) {
        std::vector<std::string> args = {"verify", d + "/session.json", "--coefficients", bad};
        if (json)
            args.push_back("--json");
        const test::CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 2) << r.out;
        EXPECT_EQ(r.out, "");
        EXPECT_NE(r.err.find("accelcal verify: " + bad + ": T: T's scale"), std::string::npos)
            << r.err;
    }
}

TEST(TableCli, DuplicateTableExperimentIdsAreRefusedByVerifyAndTrainNn)
{
    const std::string d = copyCampaign();
    QJsonObject o = json::readObjectFile(QString::fromStdString(d + "/session.json"));
    QJsonObject table = o[QStringLiteral("table")].toObject();
    QJsonArray ex = table[QStringLiteral("experiments")].toArray();
    ASSERT_GE(ex.size(), 2);
    QJsonObject second = ex[1].toObject();
    second[QStringLiteral("id")] = ex[0].toObject()[QStringLiteral("id")];
    ex[1] = second;
    table[QStringLiteral("experiments")] = ex;
    o[QStringLiteral("table")] = table;
    QString error;
    ASSERT_TRUE(json::writeObjectFile(QString::fromStdString(d + "/dup.json"), o, error));
    const std::string id = ex[0].toObject()[QStringLiteral("id")].toString().toStdString();
    for (const auto &r : {runCli({"verify", d + "/dup.json", "--coefficients", d + "/truth.json"}),
                          trainSmall(d + "/dup.json", d + "/nn.json")}) {
        EXPECT_EQ(r.exitCode, 2) << r.err;
        EXPECT_NE(r.err.find("dup.json: table.experiments[1].id: duplicate table experiment id '" +
                             id + "'"),
                  std::string::npos)
            << r.err;
    }
    EXPECT_FALSE(fs::exists(d + "/nn.json"));
}

} // namespace tst_table_cli
