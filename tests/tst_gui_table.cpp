// The "Table verification" page driven as a user would, offscreen, on the simulated campaign of
// `accelcal simulate --table`: training off the GUI thread (small network, few epochs) must give
// exactly the network nn::train gives on the same samples and the file `train-nn` writes, a
// residual network must sit on the slide calibration loaded and read back as one, the Table-1
// numbers must match the core metrics and `accelcal verify` on the exported network, Cancel must
// stop a long training, and bad files must leave a message and the loaded data untouched.
// Screenshots of every chart tab go to the build folder.
#include "support/cli_runner.h"
#include "support/gui_support.h"
#include "support/latin_words.h"
#include "support/screenshot.h"
#include "support/shared_folder.h"

#include "adapters/formats/coefficients_json.h"
#include "adapters/formats/mlp_json.h"
#include "adapters/formats/table_data.h"
#include "adapters/usecase/mlp_training.h"
#include "ui/i18n/language.h"
#include "ui/table_page.h"

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_gui_table {

using namespace accelcal;
using namespace accelcal::ui;

namespace fs = std::filesystem;

const std::string &campaign()
{
    static const std::string dir = test::sharedFolder("gui_table_campaign", [](const std::string
                                                                                   &d) {
        const test::CliResult r = test::runCli({"simulate", "--out", d, "--seed", "5", "--table"});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        const test::CliResult f =
            test::runCli({"fit", d + "/session.json", "-o", d + "/slide.json"});
        EXPECT_EQ(f.exitCode, 0) << f.err;
        return r.exitCode == 0 && f.exitCode == 0;
    });
    return dir;
}

QString session()
{
    return QString::fromStdString(campaign() + "/session.json");
}

QString slide()
{
    return QString::fromStdString(campaign() + "/slide.json");
}

/// Threads of this process (Linux): the kernel's count, so a joined thread is gone from it.
int threadCount()
{
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("Threads:", 0) == 0)
            return std::stoi(line.substr(8));
    return -1;
}

void expectSameMetrics(const ComparisonMetrics &a, const ComparisonMetrics &b)
{
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(a.mse(k), b.mse(k), 1e-12 * (1.0 + b.mse(k))) << k;
        EXPECT_NEAR(a.r(k), b.r(k), 1e-12) << k;
    }
    EXPECT_NEAR(a.rOverall, b.rOverall, 1e-12);
    EXPECT_EQ(a.samples, b.samples);
}

QJsonObject parseObject(const std::string &text)
{
    return QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
}

/// Sets a small network through the form, as a user types it.
void setSmallNetwork(TablePage &page, const QString &trainer, int epochs)
{
    page.hiddenEdit()->setText(QStringLiteral("6,6"));
    page.trainerCombo()->setCurrentIndex(page.trainerCombo()->findData(trainer));
    page.epochsSpin()->setValue(epochs);
    page.seedSpin()->setValue(3);
    page.maxSamplesSpin()->setValue(600);
    page.regularizationSpin()->setValue(2e-4);
}

TEST(GuiTable, TrainsOffTheGuiThreadAndMatchesTheCoreAndTheCli)
{
    guitest::guiApp();
    TablePage page;
    page.resize(1250, 820);
    page.show();
    ASSERT_TRUE(page.load(session())) << page.message().toStdString();
    ASSERT_TRUE(page.loadCoefficients(slide())) << page.message().toStdString();

    const LoadedSession s = loadSession(session());
    const PairedSeries table = loadTablePairs(s, session().toStdString());
    const PairedSeries ver = loadVerificationPairs(s, session().toStdString());
    ASSERT_EQ(page.tablePairs().size(), table.size());
    ASSERT_EQ(page.verificationPairs().size(), ver.size());

    // Slide calibration against the table, before any network: one row.
    ASSERT_EQ(page.comparisons().size(), 1u);
    Eigen::Matrix<double, Eigen::Dynamic, 3> slideOut;
    applyModel(readCoefficientsFile(slide()).model, ver.raw, slideOut);
    expectSameMetrics(page.comparisons()[0].metrics, compareSeries(slideOut, ver.reference));
    EXPECT_EQ(page.metricsTable()->rowCount(), 1);
    // The noise floor beside each MSE, measured on the session's static trials: the raw noise
    // through T, ≈ (g/scale·σ)² per axis (16384 counts/g, T within a few % of g/scale).
    ASSERT_TRUE(page.noise().has_value());
    EXPECT_EQ(page.noise()->origin, NoiseOrigin::StaticTrials);
    ASSERT_TRUE(page.comparisons()[0].floor.has_value());
    for (int k = 0; k < 3; ++k) {
        const double sigma = page.noise()->sigma()(k);
        EXPECT_GT(sigma, 1.0) << k; // the simulation's noise is counts, not zero
        const double analytic = std::pow(9.80665 / 16384.0 * sigma, 2);
        EXPECT_NEAR(page.comparisons()[0].floor->floor(k), analytic, 0.1 * analytic) << k;
    }
    EXPECT_EQ(page.metricsTable()->horizontalHeaderItem(4)->text(),
              QStringLiteral("Noise floor x"));
    EXPECT_NE(page.metricsTable()->item(0, 4)->text(), QStringLiteral("–"));
    EXPECT_TRUE(page.metricsTable()->item(0, 7)->text().contains(QStringLiteral("±")));
    EXPECT_TRUE(page.noiseLabel()->text().contains(QStringLiteral("static trials")))
        << page.noiseLabel()->text().toStdString();

    EXPECT_EQ(page.regularizationSpin()->value(), nn::TrainOptions{}.regularization);
    // The ranges are `accelcal train-nn`'s (nn::train_ranges).
    EXPECT_EQ(page.seedSpin()->minimum(), nn::train_ranges::seed.lo);
    EXPECT_EQ(page.seedSpin()->maximum(), nn::train_ranges::seed.hi);
    EXPECT_EQ(page.epochsSpin()->minimum(), nn::train_ranges::epochs.lo);
    EXPECT_EQ(page.epochsSpin()->maximum(), nn::train_ranges::epochs.hi);
    EXPECT_EQ(page.maxSamplesSpin()->minimum(), nn::train_ranges::maxSamples.lo);
    EXPECT_EQ(page.maxSamplesSpin()->maximum(), nn::train_ranges::maxSamples.hi);
    EXPECT_DOUBLE_EQ(page.regularizationSpin()->minimum(), 0.0);
    EXPECT_DOUBLE_EQ(page.regularizationSpin()->maximum(), 0.999999); // below 1
    setSmallNetwork(page, QStringLiteral("lm"), 25);
    page.kindCombo()->setCurrentIndex(page.kindCombo()->findData(QStringLiteral("plain")));
    QSignalSpy finished(&page, &TablePage::trainingFinished);
    // The click starts the training and returns (QTest delivers it without running the event
    // loop): however soon the worker ends, the page learns it only from the event loop, so
    // until then it shows a training in progress.
    QTest::mouseClick(page.trainButton(), Qt::LeftButton);
    EXPECT_EQ(finished.count(), 0);
    EXPECT_FALSE(page.trainButton()->isEnabled());
    EXPECT_TRUE(page.cancelButton()->isEnabled());
    EXPECT_FALSE(page.hiddenEdit()->isEnabled());
    ASSERT_TRUE(QTest::qWaitFor([&] { return finished.count() == 1; }, 120000));
    EXPECT_FALSE(page.cancelButton()->isEnabled());
    EXPECT_TRUE(page.trainButton()->isEnabled());
    ASSERT_TRUE(page.network().has_value());
    ASSERT_TRUE(page.lastTraining().has_value());

    // The pairs used: the table states' means, at most 600 (train-nn's default rule). The first
    // is the mean of every sample whose reference shares the first sample's 0.5 m/s² cell,
    // computed here.
    Eigen::MatrixXd bx, bt;
    averagePairs(table, PairAveraging{}, bx, bt);
    ASSERT_GT(bx.cols(), 10);
    const Eigen::Index stride = (bx.cols() + 599) / 600;
    ASSERT_EQ(page.trainingInputs().cols(), (bx.cols() + stride - 1) / stride);
    const auto cellOf = [&](Eigen::Index i) {
        return (table.reference.row(i).array() / 0.5).floor().matrix().eval();
    };
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (Eigen::Index i = 0; i < table.size(); ++i)
        if (cellOf(i) == cellOf(0)) {
            sum += table.raw.row(i).transpose();
            ++n;
        }
    const Eigen::Vector3d first = sum / n;
    EXPECT_LT((page.trainingInputs().col(0) - first).norm(), 1e-9 * first.norm());
    // With the slide calibration loaded the page judges the network as `train-nn
    // --coefficients` does, on the same held-out pairs, and says which to use.
    const NetworkVerdict verdict =
        judgeNetwork(page.network().value(), readCoefficientsFile(slide()).model,
                     page.trainingInputs(), page.trainingTargets(), page.lastTraining()->division);
    ASSERT_GT(verdict.pairs, 0u);
    ASSERT_TRUE(page.lastOutcome().has_value());
    EXPECT_EQ(page.lastOutcome()->beatsSlide, verdict.networkBetter);
    EXPECT_TRUE(page.message().contains(
        verdict.networkBetter
            ? QStringLiteral("held-out pairs the plain MLP beats the slide calibration on every "
                             "axis")
            : QStringLiteral("held-out pairs the MLP does not beat the slide calibration on "
                             "every axis")))
        << page.message().toStdString();
    // Its uncertainty, stated beside the slide calibration's (eq. 3.4, from the held-out pairs
    // with the session's noise removed).
    ASSERT_TRUE(page.network()->uncertainty.has_value());
    EXPECT_TRUE(page.network()->uncertainty->noiseRemoved);
    EXPECT_TRUE(page.uncertaintyLabel()->text().startsWith(
        QStringLiteral("Expanded uncertainty (k = 2) of the MLP's output: ")))
        << page.uncertaintyLabel()->text().toStdString();
    EXPECT_TRUE(page.uncertaintyLabel()->text().contains(
        QLocale().toString(page.network()->uncertainty->expanded(0), 'f', 4)));
    EXPECT_TRUE(page.uncertaintyLabel()->text().contains(QStringLiteral("The slide calibration "
                                                                        "states ")));
    // The same options on the same samples in the core give the same network.
    nn::TrainOptions opt;
    opt.hidden = {6, 6};
    opt.seed = 3;
    opt.maxEpochs = 25;
    opt.regularization = 2e-4;
    const nn::TrainResult core = nn::train(page.trainingInputs(), page.trainingTargets(), opt);
    EXPECT_EQ(page.network()->weights(), core.net.weights());
    EXPECT_EQ(page.lastTraining()->epochs, core.epochs);
    EXPECT_EQ(page.lossHistory().size(), core.history.size());
    EXPECT_EQ(page.progressBar()->value(), page.progressBar()->maximum());

    // Table 1: slide vs table, MLP vs table, slide vs MLP.
    ASSERT_EQ(page.comparisons().size(), 3u);
    const ForceSeries mlpOut = core.net.predict(ver.raw.transpose()).transpose();
    expectSameMetrics(page.comparisons()[1].metrics, compareSeries(mlpOut, ver.reference));
    expectSameMetrics(page.comparisons()[2].metrics, compareSeries(slideOut, mlpOut));
    ASSERT_EQ(page.metricsTable()->rowCount(), 3);
    EXPECT_FALSE(page.metricsTable()->item(1, 1)->text().isEmpty());

    // Exports: the network reads back with the same predictions, and `accelcal verify` on it
    // prints the numbers of the exported table.
    const QString dir = QString::fromStdString(test::scratchDir());
    const QString nnFile = dir + QStringLiteral("/nn.json");
    const QString csvFile = dir + QStringLiteral("/table.csv");
    ASSERT_TRUE(page.exportNetwork(nnFile)) << page.message().toStdString();
    ASSERT_TRUE(page.exportTable(csvFile)) << page.message().toStdString();
    EXPECT_EQ(readMlpFile(nnFile).net.predict(ver.raw.transpose()), mlpOut.transpose());
    // `train-nn` with the page's options writes the same file, training record and per-split
    // metrics included (the page's had no splits), but for the time it was made.
    const std::string cliNn = dir.toStdString() + "/cli_nn.json";
    const test::CliResult trained = test::runCli({"train-nn",
                                                  session().toStdString(),
                                                  "--trainer",
                                                  "lm",
                                                  "--hidden",
                                                  "6,6",
                                                  "--seed",
                                                  "3",
                                                  "--epochs",
                                                  "25",
                                                  "--max-samples",
                                                  "600",
                                                  "--regularization",
                                                  "2e-4",
                                                  "--kind",
                                                  "plain",
                                                  "--coefficients",
                                                  slide().toStdString(),
                                                  "--force",
                                                  "--quiet",
                                                  "-o",
                                                  cliNn});
    ASSERT_EQ(trained.exitCode, 0) << trained.err;
    const std::string guiNn = test::textWithoutCreationTime(nnFile.toStdString());
    EXPECT_NE(guiNn.find("\"splits\""), std::string::npos);
    EXPECT_EQ(guiNn, test::textWithoutCreationTime(cliNn));
    const std::string cliCsv = dir.toStdString() + "/cli_table.csv";
    const test::CliResult v =
        test::runCli({"verify", session().toStdString(), "--coefficients", slide().toStdString(),
                      "--nn", nnFile.toStdString(), "--csv", cliCsv, "--json"});
    ASSERT_EQ(v.exitCode, 0) << v.err;
    // The page's table is the file `verify --csv` writes, byte for byte (one writer).
    EXPECT_EQ(test::readText(csvFile.toStdString()), test::readText(cliCsv));
    const QJsonObject cmp = parseObject(v.out)[QStringLiteral("comparisons")].toObject();
    QFile csv(csvFile);
    ASSERT_TRUE(csv.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(csv.readAll()).split(QLatin1Char('\n'));
    ASSERT_GE(lines.size(), 4);
    EXPECT_TRUE(lines[0].startsWith(QStringLiteral("comparison,samples,mse_x")));
    const char *keys[] = {"slide_vs_reference", "mlp_vs_reference", "slide_vs_mlp"};
    for (int row = 0; row < 3; ++row) {
        const QStringList cells = lines[row + 1].split(QLatin1Char(','));
        ASSERT_EQ(cells.size(), 24) << lines[row + 1].toStdString();
        EXPECT_EQ(cells[0], QLatin1String(keys[row])); // the id, not the page's translated name
        const QJsonArray mse =
            cmp[QLatin1String(keys[row])].toObject()[QStringLiteral("mse")].toArray();
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(cells[2 + k].toDouble(), mse[k].toDouble(), 1e-9 * mse[k].toDouble())
                << keys[row] << " axis " << k;
        EXPECT_NEAR(
            cells[14].toDouble(),
            cmp[QLatin1String(keys[row])].toObject()[QStringLiteral("r_overall")].toDouble(), 1e-9);
        // The noise floor and MSE − floor of the page are those of `verify` (one core function).
        const QJsonObject c = cmp[QLatin1String(keys[row])].toObject();
        for (int k = 0; k < 3; ++k) {
            const double floor = c[QStringLiteral("noise_floor")].toArray()[k].toDouble();
            EXPECT_NEAR(cells[15 + k].toDouble(), floor, 1e-9 * floor + 1e-300) << keys[row];
            const double excess = c[QStringLiteral("mse_minus_floor")].toArray()[k].toDouble();
            EXPECT_NEAR(cells[18 + k].toDouble(), excess, 1e-9 * (std::abs(excess) + floor))
                << keys[row];
        }
    }
    const char *names[] = {"table_loss", "table_regression", "table_overlay_x", "table_overlay_y",
                           "table_overlay_z"};
    for (int tab = 0; tab < 5; ++tab) {
        page.chartTabs()->setCurrentIndex(tab);
        guitest::screenshot(&page, QString::fromLatin1(names[tab]));
    }
}

TEST(GuiTable, AResidualNetworkSitsOnTheSlideCalibrationAndReadsBackAsOne)
{
    guitest::guiApp();
    TablePage page;
    ASSERT_TRUE(page.load(session())) << page.message().toStdString();
    setSmallNetwork(page, QStringLiteral("lm"), 25);
    page.kindCombo()->setCurrentIndex(page.kindCombo()->findData(QStringLiteral("residual")));
    // Nothing to correct yet: refused with a reason.
    EXPECT_FALSE(page.startTraining());
    EXPECT_TRUE(page.message().contains(QStringLiteral("open the slide coefficients first")))
        << page.message().toStdString();
    ASSERT_TRUE(page.loadCoefficients(slide())) << page.message().toStdString();
    QSignalSpy finished(&page, &TablePage::trainingFinished);
    ASSERT_TRUE(page.startTraining()) << page.message().toStdString();
    ASSERT_TRUE(QTest::qWaitFor([&] { return finished.count() == 1; }, 120000));
    ASSERT_TRUE(page.network().has_value());
    const nn::Mlp &net = *page.network();
    ASSERT_TRUE(net.residual());
    const SensorModel model = readCoefficientsFile(slide()).model;
    EXPECT_EQ(net.base()->theta, model.theta);
    // After the candidates the bar counted eq. 3.5's five trainings without a fold, to the end.
    EXPECT_EQ(page.progressBar()->maximum(), 5);
    EXPECT_EQ(page.progressBar()->value(), 5);
    EXPECT_TRUE(page.message().startsWith(QStringLiteral("Trained the residual MLP: ")))
        << page.message().toStdString();
    EXPECT_TRUE(page.uncertaintyLabel()->text().contains(
        QStringLiteral("The network is residual: it corrects the 30-parameter calibration "
                       "slide.json")))
        << page.uncertaintyLabel()->text().toStdString();
    // The MLP row of the table is the slide calibration's output plus the network's correction.
    const PairedSeries ver = loadVerificationPairs(loadSession(session()), session().toStdString());
    Eigen::Matrix<double, Eigen::Dynamic, 3> slideOut;
    applyModel(model, ver.raw, slideOut);
    const ForceSeries mlpOut = slideOut + net.correction(ver.raw.transpose()).transpose();
    ASSERT_EQ(page.comparisons().size(), 3u);
    expectSameMetrics(page.comparisons()[1].metrics, compareSeries(mlpOut, ver.reference));
    // Exported and opened on a page with no slide calibration, it is the same calibration.
    const QString nnFile = QString::fromStdString(test::scratchDir()) + QStringLiteral("/r.json");
    ASSERT_TRUE(page.exportNetwork(nnFile)) << page.message().toStdString();
    const MlpFile back = readMlpFile(nnFile);
    ASSERT_TRUE(back.net.residual());
    EXPECT_EQ(back.baseSource.file, QStringLiteral("slide.json"));
    TablePage other;
    ASSERT_TRUE(other.load(session()));
    ASSERT_TRUE(other.loadNetwork(nnFile)) << other.message().toStdString();
    ASSERT_EQ(other.comparisons().size(), 1u);
    expectSameMetrics(other.comparisons()[0].metrics, compareSeries(mlpOut, ver.reference));
}

TEST(GuiTable, InPersianEveryNumberIsInPersianDigitsAndEveryWordPersian)
{
    guitest::guiApp();
    ASSERT_TRUE(installLanguage(QStringLiteral("fa")));
    {
        TablePage page;
        page.resize(1250, 820);
        page.show();
        ASSERT_TRUE(page.load(session())) << page.message().toStdString();
        ASSERT_TRUE(page.loadCoefficients(slide())) << page.message().toStdString();
        setSmallNetwork(page, QStringLiteral("lm"), 25);
        page.kindCombo()->setCurrentIndex(page.kindCombo()->findData(QStringLiteral("residual")));
        QSignalSpy finished(&page, &TablePage::trainingFinished);
        ASSERT_TRUE(page.startTraining()) << page.message().toStdString();
        // While it trains: how many weights on how many pairs.
        EXPECT_TRUE(guitest::latinDigitsLeft(page.message()).isEmpty())
            << page.message().toStdString();
        ASSERT_TRUE(QTest::qWaitFor([&] { return finished.count() == 1; }, 120000));
        QTest::qWait(50);
        guitest::screenshot(&page, QStringLiteral("table_trained_fa"));
        // The file names stay as they are; the rest a Persian reader reads: the summary, the
        // training's outcome (why it stopped, its epochs and seconds), the held-out verdict,
        // the uncertainty and the comparison table.
        const QStringList names{QStringLiteral("session.json"), QStringLiteral("slide.json"),
                                QStringLiteral("physics.md")};
        QStringList texts = guitest::visibleTexts(&page);
        texts << page.message();
        for (const QString &t : texts) {
            EXPECT_TRUE(guitest::latinDigitsLeft(t, names).isEmpty())
                << guitest::latinDigitsLeft(t, names).join(QStringLiteral(" | ")).toStdString()
                << "\n  in: " << t.toStdString();
        }
        // The network's and the error's names stay the acronyms the field writes (MLP, MSE).
        const QStringList words = guitest::latinWordsLeft(
            page.message(), names + QStringList{QStringLiteral("MLP"), QStringLiteral("MSE")});
        EXPECT_TRUE(words.isEmpty()) << words.join(QLatin1Char(' ')).toStdString() << "\n"
                                     << page.message().toStdString();
    }
    ASSERT_TRUE(installLanguage(QStringLiteral("en")));
}

TEST(GuiTable, CancelStopsALongTrainingAndKeepsTheBestWeights)
{
    guitest::guiApp();
    TablePage page;
    ASSERT_TRUE(page.load(session())) << page.message().toStdString();
    setSmallNetwork(page, QStringLiteral("gdm"), 10000000);
    QSignalSpy finished(&page, &TablePage::trainingFinished);
    ASSERT_TRUE(page.startTraining()) << page.message().toStdString();
    ASSERT_TRUE(QTest::qWaitFor([&] { return page.lossHistory().size() > 20; }, 60000));
    EXPECT_TRUE(page.isTraining());
    page.resize(1250, 820);
    page.show();
    QTest::qWait(300); // the loss chart is redrawn every 200 ms while training
    guitest::screenshot(&page, QStringLiteral("table_training"));
    QTest::mouseClick(page.cancelButton(), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor([&] { return finished.count() == 1; }, 60000));
    ASSERT_TRUE(page.lastTraining().has_value());
    EXPECT_EQ(page.lastTraining()->reason, nn::StopReason::Cancelled);
    EXPECT_LT(page.lastTraining()->epochs, 10000000);
    EXPECT_TRUE(page.network().has_value());
    EXPECT_TRUE(page.message().contains(QStringLiteral("cancelled")))
        << page.message().toStdString();
    EXPECT_TRUE(page.trainButton()->isEnabled());
    EXPECT_LT(page.progressBar()->value(), page.progressBar()->maximum());
}

TEST(GuiTable, DestroyingThePageWhileTrainingCancelsAndWaits)
{
    guitest::guiApp();
    auto page = std::make_unique<TablePage>();
    ASSERT_TRUE(page->load(session()));
    setSmallNetwork(*page, QStringLiteral("gdm"), 10000000);
    const int threadsBefore = threadCount();
    ASSERT_TRUE(page->startTraining());
    ASSERT_TRUE(QTest::qWaitFor([&] { return page->lossHistory().size() > 2; }, 60000));
    ASSERT_GT(threadCount(), threadsBefore); // the training's worker
    // 10 million epochs: the destructor returns only if it cancels them, and it must wait for
    // the worker (which posts to the page's runner after every epoch) before the page is gone.
    page.reset();
    // A finished QThread is detached: the kernel may list it a moment longer. Meanwhile the
    // event loop meets the reports still queued for the deleted page: they must be dropped
    // (ASan would report a use after free).
    EXPECT_TRUE(QTest::qWaitFor([&] { return threadCount() <= threadsBefore; }, 10000))
        << threadCount() << " threads, " << threadsBefore << " before the training";
}

TEST(GuiTable, BadFilesGiveAMessageAndKeepTheLoadedData)
{
    guitest::guiApp();
    TablePage page;
    ASSERT_TRUE(page.load(session()));
    const Eigen::Index loaded = page.tablePairs().size();
    const std::string dir = test::scratchDir();

    test::writeText(dir + "/garbage.json", std::string("\x01\x02{not json", 11));
    EXPECT_FALSE(page.load(QString::fromStdString(dir + "/garbage.json")));
    EXPECT_TRUE(page.message().contains(QStringLiteral("garbage.json")))
        << page.message().toStdString();
    EXPECT_FALSE(page.load(QString::fromStdString(dir + "/missing.json")));
    EXPECT_TRUE(page.message().contains(QStringLiteral("missing.json")));
    EXPECT_EQ(page.tablePairs().size(), loaded);

    // A session without table and verification sections: nothing to verify.
    fs::copy(campaign(), dir + "/c", fs::copy_options::recursive);
    QJsonObject m = parseObject(test::readText(dir + "/c/session.json"));
    m.remove(QStringLiteral("table"));
    m.remove(QStringLiteral("verification"));
    test::writeText(dir + "/c/plain.json", QJsonDocument(m).toJson().toStdString());
    EXPECT_FALSE(page.load(QString::fromStdString(dir + "/c/plain.json")));
    EXPECT_TRUE(page.message().contains(QStringLiteral("table"))) << page.message().toStdString();
    EXPECT_EQ(page.tablePairs().size(), loaded);

    // A reference file torn in the middle of the verification run: the table part still loads,
    // the problem is named.
    const std::string ref = test::readText(dir + "/c/verification_reference.csv");
    test::writeText(dir + "/c/verification_reference.csv", ref.substr(0, ref.size() / 2) + "\n");
    EXPECT_TRUE(page.load(QString::fromStdString(dir + "/c/session.json")));
    EXPECT_TRUE(page.message().contains(QStringLiteral("verification_reference.csv")))
        << page.message().toStdString();
    EXPECT_EQ(page.verificationPairs().size(), 0);
    EXPECT_GT(page.tablePairs().size(), 0);

    test::writeText(dir + "/coeffs.json",
                    "{\"format\": \"accelcal-coefficients\", \"version\": 1}");
    EXPECT_FALSE(page.loadCoefficients(QString::fromStdString(dir + "/coeffs.json")));
    EXPECT_TRUE(page.message().contains(QStringLiteral("coeffs.json")));
    test::writeText(dir + "/nn.json", "{\"format\": \"accelcal-mlp\", \"version\": 7}");
    EXPECT_FALSE(page.loadNetwork(QString::fromStdString(dir + "/nn.json")));
    EXPECT_TRUE(page.message().contains(QStringLiteral("nn.json")));
    EXPECT_FALSE(page.network().has_value());

    page.hiddenEdit()->setText(QStringLiteral("6,,6"));
    EXPECT_FALSE(page.startTraining());
    EXPECT_TRUE(page.message().contains(QStringLiteral("6,,6")));
    EXPECT_FALSE(page.isTraining());
    EXPECT_FALSE(page.exportNetwork(QString::fromStdString(dir + "/out.json")));
    EXPECT_FALSE(fs::exists(dir + "/out.json"));
}

} // namespace tst_gui_table
