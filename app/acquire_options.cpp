#include "app/acquire_options.h"

namespace accelcal::cli {

namespace {

QCommandLineOption opt(const char *name, const char *help, const char *value = nullptr,
                       const char *def = nullptr)
{
    QCommandLineOption o(QString::fromLatin1(name), QString::fromUtf8(help));
    if (value)
        o.setValueName(QString::fromLatin1(value));
    if (def)
        o.setDefaultValue(QString::fromLatin1(def));
    return o;
}

const char *const kColumnNames[5] = {"t", "ex", "ey", "ez", "temp_c"};

bool readColumns(const QString &text, parse::ParserOptions &out, QString &error)
{
    if (text == QLatin1String("auto")) {
        out.autoColumns = true;
        return true;
    }
    const QStringList parts = text.split(QLatin1Char(','));
    int idx[5] = {0, 0, 0, 0, -1};
    const int n = static_cast<int>(parts.size());
    bool ok = n == 4 || n == 5;
    for (int i = 0; ok && i < n; ++i) {
        if (i == 0 && parts[0].trimmed() == QLatin1String("-")) {
            idx[0] = -1;
            continue;
        }
        idx[i] = parts[i].trimmed().toInt(&ok);
        ok = ok && idx[i] >= 0 && idx[i] < 16;
    }
    if (!ok) {
        error = QStringLiteral("--columns: expected 'auto' or four field indices t,ex,ey,ez "
                               "such as 0,1,2,3 (t '-' for none), or five with the temperature "
                               "(°C) last such as 0,1,2,3,4, got '%1'")
                    .arg(text);
        return false;
    }
    // One field is one quantity: t = ex = ey = ez was written for 0,0,0,0.
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            if (idx[i] >= 0 && idx[i] == idx[j]) {
                error = QStringLiteral("--columns '%1': field %2 is named twice (%3 and %4); each "
                                       "quantity needs its own field")
                            .arg(text)
                            .arg(idx[i])
                            .arg(QLatin1String(kColumnNames[i]), QLatin1String(kColumnNames[j]));
                return false;
            }
    out.autoColumns = false;
    out.colT = idx[0];
    out.colEx = idx[1];
    out.colEy = idx[2];
    out.colEz = idx[3];
    out.colTemp = idx[4];
    return true;
}

} // namespace

void addParserOptions(QCommandLineParser &parser)
{
    parser.addOption(opt("format",
                         "Wire format: csv (any text lines, also Arduino label:value) "
                         "or binary (framed).",
                         "csv|binary", "csv"));
    parser.addOption(opt("columns",
                         "Which numeric fields are t,ex,ey,ez[,temp_c]: 'auto' (5 fields: t first, "
                         "temperature in °C last; 4: t first; 3: no time) or indices like "
                         "0,1,2,3 or -,0,1,2 or 0,1,2,3,4.",
                         "auto|T,X,Y,Z[,C]", "auto"));
    parser.addOption(opt("time-unit",
                         "Unit of the device timestamp: s, ms or us (32-bit counters are "
                         "unwrapped), or detect: from how fast the timestamps advance as the "
                         "samples arrive (~1e6 per second: us, ~1e3: ms, ~1: s).",
                         "detect|s|ms|us", "detect"));
    parser.addOption(opt("rate",
                         "Nominal sample rate in Hz (needed without a timestamp; "
                         "otherwise estimated).",
                         "HZ", "0"));
    parser.addOption(opt("byte-order", "Binary: le or be.", "le|be", "le"));
    parser.addOption(opt("checksum", "Binary: none, sum8 or crc16.", "none|sum8|crc16", "crc16"));
    parser.addOption(opt("no-timestamp", "Binary: frames carry no u32 timestamp."));
    parser.addOption(opt("binary-temp",
                         "Binary: frames carry an int16 temperature register after the time "
                         "(°C = raw/340 + 36.53, the MPU-6050's)."));
}

bool readParserOptions(const QCommandLineParser &parser, parse::ParserOptions &out, QString &error,
                       bool *detectTimeUnit)
{
    const QString format = parser.value(QStringLiteral("format"));
    if (format == QLatin1String("csv") || format == QLatin1String("arduino"))
        out.format = parse::WireFormat::Text;
    else if (format == QLatin1String("binary"))
        out.format = parse::WireFormat::Binary;
    else {
        error = QStringLiteral("--format: expected csv or binary, got '%1'").arg(format);
        return false;
    }
    if (!readColumns(parser.value(QStringLiteral("columns")), out, error))
        return false;
    const QString unit = parser.value(QStringLiteral("time-unit"));
    if (detectTimeUnit)
        *detectTimeUnit = unit == QLatin1String("detect");
    if (unit == QLatin1String("detect") && detectTimeUnit)
        out.timeUnit = parse::TimeUnit::Seconds; // until detected
    else if (unit == QLatin1String("s"))
        out.timeUnit = parse::TimeUnit::Seconds;
    else if (unit == QLatin1String("ms"))
        out.timeUnit = parse::TimeUnit::Milliseconds;
    else if (unit == QLatin1String("us"))
        out.timeUnit = parse::TimeUnit::Microseconds;
    else {
        error = QStringLiteral("--time-unit: expected detect, s, ms or us, got '%1'").arg(unit);
        return false;
    }
    bool ok = false;
    out.nominalRateHz = parser.value(QStringLiteral("rate")).toDouble(&ok);
    // Given, it is a sample rate: 0 (the default's "none") or 1e-9 Hz would write times that
    // the readers refuse.
    const double minRate = parser.isSet(QStringLiteral("rate")) ? 0.1 : 0.0;
    if (!ok || !(out.nominalRateHz >= minRate) || out.nominalRateHz > 1e6) {
        error = QStringLiteral("--rate: expected a rate in Hz from 0.1 to 1e6, got '%1'")
                    .arg(parser.value(QStringLiteral("rate")));
        return false;
    }
    const QString order = parser.value(QStringLiteral("byte-order"));
    if (order != QLatin1String("le") && order != QLatin1String("be")) {
        error = QStringLiteral("--byte-order: expected le or be, got '%1'").arg(order);
        return false;
    }
    out.byteOrder = order == QLatin1String("le") ? parse::ByteOrder::Little : parse::ByteOrder::Big;
    const QString ck = parser.value(QStringLiteral("checksum"));
    if (ck == QLatin1String("none"))
        out.checksum = parse::Checksum::None;
    else if (ck == QLatin1String("sum8"))
        out.checksum = parse::Checksum::Sum8;
    else if (ck == QLatin1String("crc16"))
        out.checksum = parse::Checksum::Crc16Ccitt;
    else {
        error = QStringLiteral("--checksum: expected none, sum8 or crc16, got '%1'").arg(ck);
        return false;
    }
    out.binaryTimestamp = !parser.isSet(QStringLiteral("no-timestamp"));
    out.binaryTemperature = parser.isSet(QStringLiteral("binary-temp"));
    const bool noTime = out.format == parse::WireFormat::Binary
                            ? !out.binaryTimestamp
                            : (!out.autoColumns && out.colT < 0);
    if (noTime && out.nominalRateHz <= 0.0) {
        error = QStringLiteral("--rate is required when the stream has no timestamp");
        return false;
    }
    return true;
}

void addSerialOptions(QCommandLineParser &parser)
{
    parser.addOption(opt("port",
                         "Serial port: a name (ttyUSB0) or any path (/dev/pts/3, a "
                         "symlink).",
                         "PATH"));
    parser.addOption(opt("baud", "Baud rate (standard or custom).", "B", "115200"));
    parser.addOption(opt("data-bits", "5, 6, 7 or 8.", "N", "8"));
    parser.addOption(opt("parity", "none, even, odd, space or mark.", "P", "none"));
    parser.addOption(opt("stop-bits", "1, 1.5 or 2.", "N", "1"));
}

bool readSerialOptions(const QCommandLineParser &parser, acquire::SerialSettings &out,
                       QString &error)
{
    out.port = parser.value(QStringLiteral("port"));
    if (out.port.isEmpty()) {
        error = QStringLiteral("--port is required (a device name or path)");
        return false;
    }
    bool ok = false;
    out.baud = parser.value(QStringLiteral("baud")).toInt(&ok);
    if (!ok || out.baud <= 0) {
        error = QStringLiteral("--baud: expected a positive rate, got '%1'")
                    .arg(parser.value(QStringLiteral("baud")));
        return false;
    }
    const int bits = parser.value(QStringLiteral("data-bits")).toInt(&ok);
    if (!ok || bits < 5 || bits > 8) {
        error = QStringLiteral("--data-bits: expected 5 to 8, got '%1'")
                    .arg(parser.value(QStringLiteral("data-bits")));
        return false;
    }
    out.dataBits = static_cast<QSerialPort::DataBits>(bits);
    const QString parity = parser.value(QStringLiteral("parity"));
    static const std::pair<const char *, QSerialPort::Parity> parities[] = {
        {"none", QSerialPort::NoParity},
        {"even", QSerialPort::EvenParity},
        {"odd", QSerialPort::OddParity},
        {"space", QSerialPort::SpaceParity},
        {"mark", QSerialPort::MarkParity}};
    ok = false;
    for (const auto &p : parities)
        if (parity == QLatin1String(p.first)) {
            out.parity = p.second;
            ok = true;
        }
    if (!ok) {
        error = QStringLiteral("--parity: expected none, even, odd, space or mark, got '%1'")
                    .arg(parity);
        return false;
    }
    const QString stop = parser.value(QStringLiteral("stop-bits"));
    if (stop == QLatin1String("1"))
        out.stopBits = QSerialPort::OneStop;
    else if (stop == QLatin1String("1.5"))
        out.stopBits = QSerialPort::OneAndHalfStop;
    else if (stop == QLatin1String("2"))
        out.stopBits = QSerialPort::TwoStop;
    else {
        error = QStringLiteral("--stop-bits: expected 1, 1.5 or 2, got '%1'").arg(stop);
        return false;
    }
    return true;
}

} // namespace accelcal::cli
