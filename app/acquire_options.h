#pragma once
/// \file acquire_options.h
/// Command-line options shared by the verbs that talk to a device stream (record, sim-device):
/// wire format, columns, time unit and the serial line settings.

#include "adapters/acquire/sample_source.h"

#include <QCommandLineParser>

namespace accelcal::cli {

/// Adds --format, --columns, --time-unit, --rate, --byte-order, --checksum, --no-timestamp.
void addParserOptions(QCommandLineParser &parser);
/// Reads them into `out`; returns false with `error` set for a bad value. `--time-unit detect`
/// (the default) sets `*detectTimeUnit`; without that pointer it is refused.
bool readParserOptions(const QCommandLineParser &parser, parse::ParserOptions &out, QString &error,
                       bool *detectTimeUnit = nullptr);

/// Adds --port, --baud, --data-bits, --parity, --stop-bits.
void addSerialOptions(QCommandLineParser &parser);
bool readSerialOptions(const QCommandLineParser &parser, acquire::SerialSettings &out,
                       QString &error);

} // namespace accelcal::cli
