// accelcal apply: raw samples → calibrated specific force (m/s², fixture frame).
#include "adapters/formats/coefficients_json.h"
#include "app/cli.h"
#include "core/io/samples_csv.h"

#include "core/io/output_file.h"
#include "core/model/constants.h"

#include <algorithm>
#include <limits>

using namespace accelcal;

namespace {

int run(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Apply coefficients to a samples file; writes t,fx,fy,fz (m/s², fixture frame), and "
        "temp_c when the samples have it. With a thermal model in the coefficients each sample "
        "is compensated at its temperature (clamped to the fitted range). Samples outside the "
        "range the calibration holds over, by more than the margin, are counted in a warning."));
    p.addPositionalArgument(QStringLiteral("COEFFS"), QStringLiteral("Coefficients JSON."));
    p.addPositionalArgument(QStringLiteral("SAMPLES"),
                            QStringLiteral("Samples CSV (t,ex,ey,ez[,temp_c])."));
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")},
                 QStringLiteral("Output CSV."),
                 QStringLiteral("FILE")});
    p.addOption(cli::forceCoefficientsOption());
    p.addOption({QStringLiteral("temp-margin"),
                 QStringLiteral("°C outside the calibration's temperature range before a sample "
                                "is counted in the warning (default 5)."),
                 QStringLiteral("C")});
    int code = 0;
    const QString verb = QStringLiteral("apply");
    if (!cli::parseArgs(p, verb, args, code))
        return code;
    if (p.positionalArguments().size() != 2 || !p.isSet(QStringLiteral("output")))
        return cli::fail(verb,
                         QStringLiteral("usage: accelcal apply COEFFS.json SAMPLES.csv -o OUT.csv"),
                         cli::BadInput);
    double margin = kTemperatureMarginC;
    QString error;
    if (!cli::realOption(p, QStringLiteral("temp-margin"), {0.0, 100.0}, margin, error))
        return cli::fail(verb, error, cli::BadInput);
    CoefficientsFile c;
    try {
        c = readCoefficientsFile(p.positionalArguments().at(0));
    } catch (const InputError &e) {
        return cli::fail(verb, QString::fromStdString(e.what()), cli::BadInput);
    }
    if (!cli::acceptCoefficients(verb, c, p.positionalArguments().at(0),
                                 p.isSet(QStringLiteral("force")), code))
        return code;
    TemperatureRangeCheck range(c.validRange(), margin);
    // No supported part measures beyond ±16 g (ADXL345's widest range): an output far beyond
    // it says the coefficients are not this sensor's, even when every value is finite.
    constexpr double kImplausibleMps2 = 2.0 * 16.0 * kStandardGravity;
    std::size_t implausible = 0;
    double firstImplausibleT = 0.0, largest = 0.0;
    bool withTemp = false;
    // Streamed block by block (memory does not grow with the file) into a temporary beside the
    // output, renamed over it only once the whole input was read: a bad line anywhere leaves no
    // output, and an earlier file of that name as it was.
    const QString outName = p.value(QStringLiteral("output"));
    OutputFile out;
    std::string werr;
    if (!out.open(outName.toStdString(), werr))
        return cli::fail(verb, QString::fromStdString(werr),
                         out.refused() ? cli::BadInput : cli::Failure);
    constexpr std::size_t kBlockSamples = 1 << 16;
    std::string text;
    text.reserve(kBlockSamples * 72);
    std::size_t written = 0;
    std::vector<Diagnosis> notes;
    try {
        notes = readSamplesCsvBlocks(
            p.positionalArguments().at(1).toStdString(), kBlockSamples,
            [&](const SampleSeries &block) {
                if (written == 0) {
                    withTemp = block.hasTemperature();
                    if (!c.forced.isEmpty()) // the output's first line says what it was made with
                        text += "# " + forcedBanner(c.forced).toStdString() + "\n";
                    text += withTemp ? "t,fx,fy,fz,temp_c\n" : "t,fx,fy,fz\n";
                }
                for (std::size_t i = 0; i < block.size(); ++i) {
                    const double temp =
                        withTemp ? block.temp[i] : std::numeric_limits<double>::quiet_NaN();
                    range.add(block.t[i], temp);
                    const Vec3 f = c.calibrate(block.e[i], temp);
                    if (!f.allFinite()) // never write inf or nan
                        throw InputError(
                            {}, cli::nonFiniteCalibration(p.positionalArguments().at(1), block.t[i],
                                                          p.positionalArguments().at(0))
                                    .toStdString());
                    if (f.norm() > kImplausibleMps2) {
                        if (implausible++ == 0)
                            firstImplausibleT = block.t[i];
                        largest = std::max(largest, f.norm());
                    }
                    text += withTemp ? formatSampleLine(block.t[i], f, temp)
                                     : formatSampleLine(block.t[i], f);
                    text += '\n';
                }
                out.write(text);
                text.clear();
                written += block.size();
            });
    } catch (const InputError &e) {
        out.cancel();
        return cli::fail(verb, QString::fromStdString(e.what()), cli::BadInput);
    }
    for (const Diagnosis &n : notes)
        cli::err(QStringLiteral("note: %1\n").arg(QString::fromStdString(n.english())));
    const QString samplesName = p.positionalArguments().at(1);
    if (!withTemp && c.thermal)
        cli::err(QStringLiteral("warning: %1 has no temperature: the thermal model of %2 was not "
                                "applied (the output is the calibration at %3 °C)\n")
                     .arg(samplesName, p.positionalArguments().at(0))
                     .arg(c.thermal->refC, 0, 'f', 1));
    else if (withTemp && !c.validRange())
        cli::err(QStringLiteral("note: %1 does not record the temperature it was calibrated at: "
                                "the samples' temperature cannot be checked against it\n")
                     .arg(p.positionalArguments().at(0)));
    if (implausible > 0)
        cli::err(QStringLiteral("warning: %1 of %2 samples calibrate to more than 32 g (the first "
                                "at t = %3 s, the largest %4 m/s²); no supported part measures "
                                "beyond ±16 g: are %5 this sensor's coefficients, and its "
                                "samples in the units they expect?\n")
                     .arg(implausible)
                     .arg(written)
                     .arg(firstImplausibleT, 0, 'f', 3)
                     .arg(largest, 0, 'g', 3)
                     .arg(p.positionalArguments().at(0)));
    if (withTemp && range.missing() > 0)
        cli::err(QStringLiteral("warning: %1 of %2 samples have no temperature%3\n")
                     .arg(range.missing())
                     .arg(range.seen())
                     .arg(c.thermal ? QStringLiteral(" and were not compensated") : QString()));
    if (const std::string w = range.warning(c.thermal.has_value()); !w.empty())
        cli::err(QStringLiteral("warning: %1\n").arg(QString::fromStdString(w)));
    if (!out.commit(werr))
        return cli::fail(verb, QString::fromStdString(werr), cli::Failure);
    cli::out(QStringLiteral("wrote %1 samples to %2\n").arg(written).arg(outName));
    return cli::Ok;
}

} // namespace

ACCELCAL_VERB(apply, "apply", "apply coefficients to a samples file", run);
