// SPDX-License-Identifier: MIT
#include "TuneExport.h"

#include "CliCommands.h"
#include "Console.h"

#include "BoundedReader.h"
#include "Preset.h"
#include "SafeFile.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>

namespace hsmc::app {

namespace {

int usage(const QString& m)
{
    Console::err("hsmc-cli tune export: " + m + "\nTry 'hsmc-cli tune export --help'.\n");
    return kExitUsage;
}

int fail(int code, const QString& m)
{
    Console::err("hsmc-cli tune export: " + m + '\n');
    return code;
}

}  // namespace

int TuneExport::run(const QStringList& args)
{
    QCommandLineParser p;
    p.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    p.setApplicationDescription(
        "Write the preset of one point of an nsga2 tuning's Pareto front. The points are numbered by\n"
        "their row in DIR/pareto.csv, 1 first (for hsmc-cli tune, its rank column: 1 has the lowest first\n"
        "objective); hsmc-cli tune already wrote each as DIR/pareto/point-NNN.json (the column preset),\n"
        "and this copies point I to FILE, e.g. to run it with 'hsmc-cli run --preset FILE' or open it in\n"
        "the lab. DIR may also be a folder of 'hsmc-cli tune merge': its pareto.csv names each point's\n"
        "restart folder (as given to merge, so run export from the same folder), whose preset is copied.\n\n"
        "Exit codes: 0 written, 1 FILE could not be written, 2 bad input (no such point, no front in DIR;\n"
        "nothing written).");
    p.addHelpOption();
    p.addPositionalArgument("DIR", "The output folder of 'hsmc-cli tune --algorithm nsga2'.");
    const QCommandLineOption point{"point", "The point's row in pareto.csv: 1, 2, … (required).", "I"};
    const QCommandLineOption out{"out", "The preset file to write (required).", "FILE"};
    p.addOptions({point, out});
    if (!p.parse(QStringList{"hsmc-cli tune export"} + args)) return usage(p.errorText());
    if (p.isSet("help")) return Console::out(p.helpText()) ? kExitOk : kExitIo;
    if (p.positionalArguments().size() != 1) return usage("give exactly one tuning folder DIR");
    if (!p.isSet(point)) return usage("--point I is required");
    if (!p.isSet(out) || p.value(out).isEmpty()) return usage("--out FILE is required");
    const QString dir = p.positionalArguments().front();
    const QDir d(dir);

    QString error;
    io::BoundedReader::Limits limits;
    limits.maxBytes = qint64{1} << 30;
    limits.what = QStringLiteral("a tuning's front");
    const QString csvPath = d.filePath("pareto.csv");
    if (!QFileInfo::exists(csvPath))
        return fail(kExitUsage, dir + " has no pareto.csv: only an nsga2 tuning has a front; nothing written");
    const auto csv = io::BoundedReader::read(csvPath, limits, &error);
    if (!csv) return fail(kExitUsage, error + "; nothing written");
    const QList<QByteArray> lines = csv->trimmed().split('\n');
    const QList<QByteArray> header = lines.value(0).split(',');
    const qsizetype rankAt = header.indexOf("rank");
    const qsizetype presetAt = header.indexOf("preset");
    const qsizetype restartAt = header.indexOf("restart");
    if (rankAt < 0 || presetAt < 0)
        return fail(kExitUsage,
                    csvPath + " has no rank or preset column (written by an older hsmc-cli tune?); nothing written");
    const qsizetype points = lines.size() - 1;
    bool ok = false;
    const qlonglong wanted = p.value(point).toLongLong(&ok);
    if (!ok || wanted < 1 || wanted > points)
        return fail(kExitUsage, QStringLiteral("--point '%1': %2 has points 1 … %3; nothing written")
                                    .arg(p.value(point), csvPath)
                                    .arg(points));
    // The front's rows in rank order: row I is rank I (a merged front carries its restarts' ranks,
    // so the row, not the rank column, numbers its points).
    const QList<QByteArray> row = lines[static_cast<qsizetype>(wanted)].split(',');
    if (row.size() != header.size())
        return fail(kExitUsage, QStringLiteral("%1, line %2: %3 fields, expected %4; nothing written")
                                    .arg(csvPath)
                                    .arg(wanted + 1)
                                    .arg(row.size())
                                    .arg(header.size()));
    const QString base = restartAt >= 0 ? QString::fromUtf8(row[restartAt]) : dir;
    const QString presetPath = QDir(base).filePath(QString::fromUtf8(row[presetAt]));
    const io::PresetResult preset = io::loadPreset(presetPath);
    if (!preset.ok()) return fail(kExitUsage, presetPath + ": " + preset.error + "; nothing written");
    limits.maxBytes = io::kMaxPresetBytes;
    limits.what = QStringLiteral("a preset");
    const auto bytes = io::BoundedReader::read(presetPath, limits, &error);
    if (!bytes) return fail(kExitUsage, error + "; nothing written");
    if (!io::writeFileAtomically(p.value(out), *bytes, &error)) return fail(kExitIo, error);
    return Console::out(QStringLiteral("point %1 of %2 (%3) written to %4\n")
                            .arg(wanted)
                            .arg(points)
                            .arg(presetPath, p.value(out)))
               ? kExitOk
               : kExitIo;
}

}  // namespace hsmc::app
