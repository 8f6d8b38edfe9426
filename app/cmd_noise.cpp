// accelcal noise: overlapping Allan deviation of a static recording per axis, with the white-
// noise density and bias instability read off it.

#include "adapters/formats/coefficients_json.h"
#include "adapters/formats/json_util.h"
#include "app/cli.h"
#include "core/io/samples_csv.h"
#include "core/signal/allan.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

using namespace accelcal;

namespace {

const QString kVerb = QStringLiteral("noise");

struct Range
{
    double begin = -std::numeric_limits<double>::infinity();
    double end = std::numeric_limits<double>::infinity();
};

bool readRange(const QCommandLineParser &p, Range &r, QString &error)
{
    for (const auto &[name, target] :
         {std::pair{QStringLiteral("begin"), &r.begin}, std::pair{QStringLiteral("end"), &r.end}}) {
        if (!p.isSet(name))
            continue;
        bool ok = false;
        *target = p.value(name).toDouble(&ok);
        if (!ok || !std::isfinite(*target)) {
            error =
                QStringLiteral("--%1: expected a time in s, got \"%2\"").arg(name, p.value(name));
            return false;
        }
    }
    if (!(r.begin < r.end)) {
        error = QStringLiteral("--begin must be before --end");
        return false;
    }
    return true;
}

QJsonArray array(const Vec3 &v)
{
    return QJsonArray{v.x(), v.y(), v.z()};
}

QJsonObject toJson(const AllanResult &r, const QString &units)
{
    QJsonArray tau;
    QJsonArray ax[3];
    for (const AllanPoint &p : r.points) {
        tau.append(p.tau);
        for (int a = 0; a < 3; ++a)
            ax[a].append(p.deviation(a));
    }
    return QJsonObject{
        {QStringLiteral("format"), QStringLiteral("accelcal-noise")},
        {QStringLiteral("version"), 1},
        {QStringLiteral("units"), units},
        {QStringLiteral("sample_period_s"), r.samplePeriod},
        {QStringLiteral("tau_s"), tau},
        {QStringLiteral("adev"), QJsonObject{{QStringLiteral("x"), ax[0]},
                                             {QStringLiteral("y"), ax[1]},
                                             {QStringLiteral("z"), ax[2]}}},
        {QStringLiteral("white_noise_density"), array(r.whiteNoiseDensity)},
        {QStringLiteral("bias_instability"), array(r.biasInstability)},
        {QStringLiteral("bias_instability_tau_s"), array(r.biasInstabilityTau)},
    };
}

void printText(const AllanResult &r, const QString &units)
{
    cli::out(QStringLiteral("overlapping Allan deviation [%1], sample period %2 s\n")
                 .arg(units)
                 .arg(r.samplePeriod));
    cli::out(
        QStringLiteral("       tau[s]         adev_x         adev_y         adev_z  clusters\n"));
    for (const AllanPoint &p : r.points)
        cli::out(QStringLiteral("%1 %2 %3 %4 %5\n")
                     .arg(p.tau, 12, 'g', 5)
                     .arg(p.deviation.x(), 14, 'g', 5)
                     .arg(p.deviation.y(), 14, 'g', 5)
                     .arg(p.deviation.z(), 14, 'g', 5)
                     .arg(p.clusters, 9));
    const Vec3 &n = r.whiteNoiseDensity;
    const Vec3 &b = r.biasInstability;
    cli::out(QStringLiteral("white-noise density [%1/sqrt(Hz)]: %2 %3 %4\n")
                 .arg(units)
                 .arg(n.x(), 0, 'g', 4)
                 .arg(n.y(), 0, 'g', 4)
                 .arg(n.z(), 0, 'g', 4));
    cli::out(QStringLiteral("bias instability [%1]: %2 %3 %4 (at tau %5, %6, %7 s)\n")
                 .arg(units)
                 .arg(b.x(), 0, 'g', 4)
                 .arg(b.y(), 0, 'g', 4)
                 .arg(b.z(), 0, 'g', 4)
                 .arg(r.biasInstabilityTau.x())
                 .arg(r.biasInstabilityTau.y())
                 .arg(r.biasInstabilityTau.z()));
}

int run(const QCommandLineParser &p)
{
    const QStringList pos = p.positionalArguments();
    if (pos.size() != 1)
        return cli::fail(kVerb,
                         QStringLiteral("expected one SAMPLES file (see accelcal noise "
                                        "--help)"),
                         cli::BadInput);
    Range range;
    QString error;
    if (!readRange(p, range, error))
        return cli::fail(kVerb, error, cli::BadInput);
    std::optional<CoefficientsFile> coeff;
    if (p.isSet(QStringLiteral("coefficients"))) {
        coeff = readCoefficientsFile(p.value(QStringLiteral("coefficients")));
        int code = 0;
        if (!cli::acceptCoefficients(kVerb, *coeff, p.value(QStringLiteral("coefficients")),
                                     p.isSet(QStringLiteral("force")), code))
            return code;
    }
    // Only the three axes of the samples in range are kept (24 B a sample), read block by
    // block; the median period is counted over the distinct intervals as they come, and y
    // becomes the Allan sums in place.
    const std::string path = pos.front().toStdString();
    std::vector<Vec3> y;
    IntervalMedian period;
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(path, ec);
    if (!ec) // untouched capacity costs no memory; growing by doubling would copy
        y.reserve(static_cast<std::size_t>(bytes / 24) + 1);
    readSamplesCsvBlocks(path, 1 << 16, [&](const SampleSeries &block) {
        for (std::size_t i = 0; i < block.size(); ++i) {
            if (block.t[i] < range.begin || block.t[i] > range.end)
                continue;
            period.add(block.t[i]);
            y.push_back(coeff ? coeff->model.apply(block.e[i]) : block.e[i]);
            if (!y.back().allFinite())
                throw InputError({},
                                 cli::nonFiniteCalibration(pos.front(), block.t[i],
                                                           p.value(QStringLiteral("coefficients")))
                                     .toStdString());
        }
    });
    if (y.size() < 8)
        return cli::fail(kVerb,
                         QStringLiteral("%1: only %2 samples in the chosen time range, the Allan "
                                        "deviation needs at least 8")
                             .arg(pos.front())
                             .arg(y.size()),
                         cli::BadInput);
    // A stuck or saturated axis has no noise: its zero densities would be printed as results
    // and written to a noise file that the estimators (rightly) refuse.
    for (int a = 0; a < 3; ++a)
        if (std::all_of(y.begin(), y.end(), [&](const Vec3 &v) { return v[a] == y.front()[a]; }))
            return cli::fail(kVerb,
                             QStringLiteral("%1: axis %2 does not vary (every sample is %3): there "
                                            "is no noise to measure (a stuck or saturated sensor?)")
                                 .arg(pos.front())
                                 .arg(QLatin1Char("xyz"[a]))
                                 .arg(y.front()[a], 0, 'g', 9),
                             cli::BadInput);
    const QString units = coeff ? QStringLiteral("m/s^2") : QStringLiteral("raw units");
    const AllanResult r = allanDeviationInPlace(y, period.median());
    // Made with a forced file: the result says so first, as every output of one does.
    const QString banner =
        coeff && !coeff->forced.isEmpty() ? forcedBanner(coeff->forced) : QString();
    if (p.isSet(QStringLiteral("json"))) {
        QJsonObject o = toJson(r, units);
        if (!banner.isEmpty())
            o[QStringLiteral("forced")] = banner;
        cli::out(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)));
    } else {
        if (!banner.isEmpty())
            cli::out(banner + QStringLiteral("\n"));
        printText(r, units);
    }
    return cli::Ok;
}

int noise(const QStringList &args)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("SAMPLES"),
                                 QStringLiteral("A static recording (t,ex,ey,ez or t x y z)."));
    parser.addOptions({
        {QStringLiteral("json"), QStringLiteral("Print JSON instead of a table.")},
        {QStringLiteral("begin"), QStringLiteral("Use samples from this time (s)."),
         QStringLiteral("T")},
        {QStringLiteral("end"), QStringLiteral("Use samples up to this time (s)."),
         QStringLiteral("T")},
        {QStringLiteral("coefficients"),
         QStringLiteral("Calibrate first (coefficients JSON): results in m/s^2."),
         QStringLiteral("C.json")},
    });
    parser.addOption(cli::forceCoefficientsOption());
    int code = 0;
    if (!cli::parseArgs(parser, kVerb, args, code))
        return code;
    try {
        return run(parser);
    } catch (const InputError &e) {
        return cli::fail(kVerb, QString::fromStdString(e.what()), cli::BadInput);
    }
}

} // namespace

ACCELCAL_VERB(noise, "noise",
              "Allan deviation, white-noise density and bias instability of a static recording",
              noise);
