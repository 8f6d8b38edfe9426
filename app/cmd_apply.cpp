// accelcal apply: raw samples → calibrated specific force (m/s², fixture frame).
#include "app/cli.h"
#include "core/formats/coefficients_json.h"
#include "core/io/samples_csv.h"

#include <QSaveFile>

using namespace accelcal;

namespace {

int run(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Apply coefficients to a samples file; writes t,fx,fy,fz (m/s², fixture frame)."));
    p.addPositionalArgument(QStringLiteral("COEFFS"), QStringLiteral("Coefficients JSON."));
    p.addPositionalArgument(QStringLiteral("SAMPLES"), QStringLiteral("Samples CSV (t,ex,ey,ez)."));
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")},
                 QStringLiteral("Output CSV."),
                 QStringLiteral("FILE")});
    int code = 0;
    const QString verb = QStringLiteral("apply");
    if (!cli::parseArgs(p, verb, args, code))
        return code;
    if (p.positionalArguments().size() != 2 || !p.isSet(QStringLiteral("output")))
        return cli::fail(verb,
                         QStringLiteral("usage: accelcal apply COEFFS.json SAMPLES.csv -o OUT.csv"),
                         cli::BadInput);
    CoefficientsFile c;
    try {
        c = readCoefficientsFile(p.positionalArguments().at(0));
    } catch (const InputError &e) {
        return cli::fail(verb, QString::fromStdString(e.what()), cli::BadInput);
    }
    // Streamed block by block (memory does not grow with the file) into a temporary beside the
    // output, renamed over it only once the whole input was read: a bad line anywhere leaves no
    // output, and an earlier file of that name as it was.
    QSaveFile out(p.value(QStringLiteral("output")));
    if (!out.open(QIODevice::WriteOnly))
        return cli::fail(verb, out.fileName() + QStringLiteral(": ") + out.errorString(),
                         cli::Failure);
    constexpr std::size_t kBlockSamples = 1 << 16;
    std::string text = "t,fx,fy,fz\n";
    text.reserve(kBlockSamples * 64);
    std::size_t written = 0;
    std::vector<std::string> notes;
    try {
        notes = readSamplesCsvBlocks(
            p.positionalArguments().at(1).toStdString(), kBlockSamples,
            [&](const SampleSeries &block) {
                for (std::size_t i = 0; i < block.size(); ++i) {
                    const Vec3 f = c.model.apply(block.e[i]);
                    if (!f.allFinite()) // never write inf or nan
                        throw InputError(
                            {}, cli::nonFiniteCalibration(p.positionalArguments().at(1), block.t[i],
                                                          p.positionalArguments().at(0))
                                    .toStdString());
                    text += formatSampleLine(block.t[i], f);
                    text += '\n';
                }
                out.write(text.data(), static_cast<qint64>(text.size()));
                text.clear();
                written += block.size();
            });
    } catch (const InputError &e) {
        out.cancelWriting();
        return cli::fail(verb, QString::fromStdString(e.what()), cli::BadInput);
    }
    for (const std::string &n : notes)
        cli::err(QStringLiteral("note: %1\n").arg(QString::fromStdString(n)));
    if (!out.commit())
        return cli::fail(verb, out.fileName() + QStringLiteral(": ") + out.errorString(),
                         cli::Failure);
    cli::out(QStringLiteral("wrote %1 samples to %2\n").arg(written).arg(out.fileName()));
    return cli::Ok;
}

} // namespace

ACCELCAL_VERB(apply, "apply", "apply coefficients to a samples file", run);
