#pragma once
/// \file cli.h
/// Headless verbs of the `accelcal` executable. Each verb is a function taking its arguments
/// (without the program name and the verb) and returning the process exit code:
///   0 ok, 1 failure at run time, 2 bad input or usage, 3 fit not determined.

#include "adapters/formats/coefficients_json.h"
#include "core/base/number_range.h"
#include <QCommandLineParser>
#include <QStringList>

#include <functional>
#include <string>
#include <vector>

namespace accelcal::cli {

enum ExitCode : int { Ok = 0, Failure = 1, BadInput = 2, NotDetermined = 3 };

struct Verb
{
    QString name;
    QString summary;
    std::function<int(const QStringList &args)> run;
    /// The verb paints (fonts, charts, PDF) but opens no window: main() creates a QApplication
    /// instead of a QCoreApplication, on the offscreen platform unless QT_QPA_PLATFORM is set.
    bool needsGui = false;
};

/// All verbs registered so far, sorted by name.
std::vector<Verb> &verbs();

/// Registers a verb at static-initialisation time.
struct Registrar
{
    Registrar(const char *name, const char *summary, int (*run)(const QStringList &),
              bool needsGui = false);
};

/// Parses `args` for verb `name`, handling --help. Returns false if the caller should return
/// `exitCode` at once (help printed, or a usage error reported on stderr).
bool parseArgs(QCommandLineParser &parser, const QString &name, const QStringList &args,
               int &exitCode);

/// An option a verb cannot run without: its name and how the message shows it ("-o NN.json").
struct RequiredOption
{
    QString name, shown;
};

/// Checks that exactly one positional argument (`positional`, e.g. "SESSION.json") and every
/// required option were given. Otherwise reports "accelcal VERB: expected one SESSION.json (see
/// accelcal VERB --help)" or "accelcal VERB: -o NN.json is required", sets `exitCode` to
/// BadInput and returns false.
bool checkArgs(const QCommandLineParser &p, const QString &verb, const QString &positional,
               const std::vector<RequiredOption> &required, int &exitCode);

/// The range a numeric option must lie in; an open end excludes its bound (core/base).
using Range = NumberRange;

/// Reads option `name` as a finite number inside `range` into `value`, which is left as it is
/// when the option is not given. Otherwise returns false with `error` = "--NAME 'TEXT' must be a
/// number from LO to HI" (worded "above LO", "below HI" for open ends).
bool realOption(const QCommandLineParser &p, const QString &name, const Range &range, double &value,
                QString &error);

/// The same for a whole number in [lo, hi] ("must be a whole number from LO to HI").
bool intOption(const QCommandLineParser &p, const QString &name, long long lo, long long hi,
               long long &value, QString &error);
bool intOption(const QCommandLineParser &p, const QString &name, const WholeRange &range,
               long long &value, QString &error);

/// Writes to stdout / stderr (UTF-8, flushed).
void out(const QString &text);
void err(const QString &text);

/// "accelcal VERB: message" on stderr; returns `code`.
int fail(const QString &verb, const QString &message, int code);

/// Why a verb refuses to go on when coefficients turn a sample into inf or NaN (rather than
/// write or print it): "SAMPLES: the sample at t = T s calibrates to a value that is not finite
/// (COEFFS does not fit this sensor's output)".
QString nonFiniteCalibration(const QString &samplesFile, double t, const QString &coefficientsFile);

/// Checks before any work that `path` names an output AccelCal may write (core/io/output_file.h:
/// a new or regular file, a link to one, a character device or a FIFO). False with `code` =
/// BadInput after "accelcal VERB: path: why" on stderr.
bool checkOutput(const QString &verb, const QString &path, int &code);

/// Writes `text` to -o (core/io/output_file.h: a regular file atomically, a device or FIFO
/// directly, never a folder) and prints "wrote PATH (what)", or prints it on stdout without -o.
/// Returns Ok, BadInput (an output AccelCal may not write) or Failure (the write failed), the
/// message on stderr.
int writeTextOutput(const QCommandLineParser &p, const QString &verb, const std::string &text,
                    const QString &what);

/// --force of a verb that reads coefficients: use a file exported with --force.
QCommandLineOption forceCoefficientsOption();

/// The one policy for a forced coefficients file (forcedUse()): false with `code` =
/// NotDetermined after the refusal on stderr; true after the warning (`force`), or silently when
/// the file is not forced.
bool acceptCoefficients(const QString &verb, const CoefficientsFile &c, const QString &fileName,
                        bool force, int &code);

/// Prints each of `warnings` as "warning: W" on stderr.
void warnAll(const std::vector<std::string> &warnings);

/// --allow-overlap, of every verb that fits a session's trials (checkTrialOverlaps()).
QCommandLineOption allowOverlapOption();

} // namespace accelcal::cli

#define ACCELCAL_VERB(ident, name, summary, fn)                                                    \
    static const ::accelcal::cli::Registrar accelcal_verb_registrar_##ident(name, summary, fn)

/// A verb that paints (see Verb::needsGui).
#define ACCELCAL_GUI_VERB(ident, name, summary, fn)                                                \
    static const ::accelcal::cli::Registrar accelcal_verb_registrar_##ident(name, summary, fn, true)
