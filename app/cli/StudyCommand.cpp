// SPDX-License-Identifier: MIT
#include "StudyCommand.h"

#include "QtText.h"

#include "CliCommands.h"
#include "Console.h"
#include "OptionValues.h"
#include "SlurmCommands.h"
#include "StudyCellRun.h"
#include "StudyFinalFiles.h"
#include "StudyMerge.h"
#include "StudyRunsCsv.h"
#include "StudyShards.h"
#include "TraceRun.h"

#include "Preset.h"
#include "SafeFile.h"
#include "StudyFile.h"

#include "control/ControllerKind.h"
#include "study/StudyStats.h"

#include <QCommandLineParser>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <vector>

namespace hsmc::app {

namespace {

using io::qs;

int usage(const QString& m)
{
    Console::err("hsmc-cli: " + m + "\nTry 'hsmc-cli study --help'.\n");
    return kExitUsage;
}

int fail(int code, const QString& m)
{
    Console::err("hsmc-cli: " + m + '\n');
    return code;
}

// Cell I: its scenario as a preset and each lane's trace, to check against `hsmc-cli run`.
int writeCell(const io::StudyDocument& doc, std::size_t index, const QString& dir)
{
    const core::StudySpec& s = doc.spec;
    const core::CellScenario cell = core::cellScenario(s, index);
    if (cell.refused)
        return fail(kExitUsage,
                    QStringLiteral("cell %1 cannot run: %2 (nothing written)").arg(index).arg(qs(*cell.refused)));
    if (!QDir().mkpath(dir)) return fail(kExitIo, QStringLiteral("cannot create the folder %1").arg(dir));
    QString error;
    const QString stem = QDir(dir).filePath(QStringLiteral("cell-%1").arg(index));
    io::PresetInfo info{QStringLiteral("%1, cell %2").arg(qs(s.name)).arg(index), {}};
    if (!io::savePreset(stem + ".json", cell.scenario, info, &error)) return fail(kExitIo, error);
    const auto prefixes = io::StudyRunsCsv::lanePrefixes(s);
    bool stopped = false;
    QString report;
    for (std::size_t l = 0; l < cell.scenario.lanes.size(); ++l) {
        io::SafeFile out(stem + '-' + qs(prefixes[l]) + ".csv");
        if (!out.open(QIODevice::WriteOnly)) return fail(kExitIo, out.errorString());
        core::RunResult result;
        if (!runTraceCsv(cell.scenario, {}, l, out, &result)) return fail(kExitIo, out.errorString());
        const auto& kind = core::controllerKind(cell.scenario.lanes[l].controller);
        report += QStringLiteral("%1: %2\n")
                      .arg(qs(kind.displayName),
                           result.finished()
                               ? QStringLiteral("reached %1 s").arg(result.tEnd)
                               : QStringLiteral("stopped at %1 s: %2").arg(result.tEnd).arg(qs(result.message)));
        stopped = stopped || !result.finished();
    }
    report += QStringLiteral("wrote %1.json and its traces\n").arg(stem);
    if (!Console::out(report)) return kExitIo;
    return stopped ? kExitDiverged : kExitOk;
}

int runStudy(const io::StudyDocument& doc, const QString& dirPath, int threads, core::StudyMetric metric)
{
    const QByteArray canonical = io::studyToJson(doc);
    const QByteArray hash = QCryptographicHash::hash(canonical, QCryptographicHash::Sha256).toHex();
    const QDir dir(dirPath);
    QString error;
    // Results of another study in DIR are never overwritten or mixed with these.
    if (!StudyFinalFiles::folderIsFree(dirPath, canonical, &error)) return fail(kExitUsage, error);
    if (!QDir().mkpath(dirPath)) return fail(kExitIo, QStringLiteral("cannot create the folder %1").arg(dirPath));

    const QString partial = dir.filePath(QStringLiteral("runs.partial.csv"));
    std::vector<core::CellResult> results;
    const int code = StudyCellRun::run(
        doc.spec, hash, partial, [](std::size_t) { return true; }, threads, &results);
    if (code != kExitOk) return code;
    if (!StudyFinalFiles::write(doc, canonical, results, metric, dirPath, &error)) return fail(kExitIo, error);
    if (!QFile::remove(partial))
        Console::err(QStringLiteral("hsmc-cli: warning: %1 could not be removed\n").arg(partial));
    return Console::out(StudyFinalFiles::report(doc, results, dirPath)) ? kExitOk : kExitIo;
}

}  // namespace

bool wantsStudy(const QStringList& args)
{
    return !args.isEmpty() && args.first() == QLatin1String("study");
}

int cmdStudy(const QStringList& args)
{
    if (wantsSlurm(args)) return cmdStudySlurm(args);
    QCommandLineParser p;
    p.setApplicationDescription(
        "Run a robustness study: the study file STUDY varies a base scenario over a grid of one or two\n"
        "variables, or over random draws (Monte-Carlo); every cell runs each controller side by side on\n"
        "the same draw. Writes into DIR: runs.csv (one row per cell), summary.json, summary.md and\n"
        "summary.html (success rates with Wilson 95 % intervals, McNemar's test, quantiles of each metric\n"
        "and of the paired difference with the Wilcoxon signed-rank test), map-success and map-METRIC\n"
        "(grid) or distributions (Monte-Carlo) as PNG and SVG, and study.json (the study as run).\n\n"
        "Ctrl+C stops after the cells in progress; what is done is kept in DIR/runs.partial.csv and the\n"
        "same command continues from there (exit code 130 when stopped). The built-in studies are\n"
        "':/studies/NAME.json'; 'hsmc-cli study --list' lists them.\n\n"
        "On several machines (a cluster's job array): 'hsmc-cli study STUDY --shard K/N --out DIR' runs\n"
        "shard K of N (K from 0, as SLURM_ARRAY_TASK_ID) — the cells whose index i has i % N == K —\n"
        "resumably (DIR/shards/shard-K-of-N.partial.csv), and once it is complete writes\n"
        "DIR/shards/shard-K-of-N.csv and DIR/study.json; 'hsmc-cli study merge DIR… --out DIR' then\n"
        "writes exactly the files of the whole study, or names the missing or duplicated shards, writes\n"
        "nothing and exits with 2 (see 'hsmc-cli study merge --help'). 'hsmc-cli study STUDY\n"
        "--missing-shards N --out DIR' prints the shards of N not yet complete in DIR, comma-separated\n"
        "(an empty line when none), to resubmit only those. DIR must be a folder every machine sees.\n"
        "With Slurm, 'hsmc-cli study STUDY --slurm --help': the shards and the merge as jobs.");
    p.addHelpOption();
    p.addPositionalArgument("STUDY", "The study file (a path or :/studies/NAME.json).");
    QCommandLineOption outOpt{"out", "Output folder (required; created if missing).", "DIR"};
    QCommandLineOption threadsOpt{"threads",
                                  "Worker threads (1–256; default: one per core). Results do not depend on it.", "N"};
    QCommandLineOption metricOpt{"metric",
                                 "The map's metric: settling_time, iae, peak_u, rms_u_last_s, chattering or success "
                                 "(default: the study's colour_by).",
                                 "ID"};
    QCommandLineOption cellOpt{
        "cell",
        "Only cell I: write DIR/cell-I.json (its scenario as a preset) and DIR/cell-I-<controller>.csv "
        "(each lane's trace, as 'hsmc-cli run --csv' writes it).",
        "I"};
    QCommandLineOption listOpt{"list", "List the built-in studies."};
    QCommandLineOption shardOpt{"shard",
                                "Only shard K of N (0 ≤ K < N): the cells whose index i has i % N == K; writes "
                                "DIR/shards/shard-K-of-N.csv once they are all done.",
                                "K/N"};
    QCommandLineOption missingOpt{
        "missing-shards", "Print the shards of N with no complete shard file in DIR, comma-separated; run nothing.",
        "N"};
    p.addOptions({outOpt, threadsOpt, metricOpt, cellOpt, listOpt, shardOpt, missingOpt});
    // "merge" is a subcommand; a study file of that name is './merge'.
    if (!args.isEmpty() && args.first() == QLatin1String("merge")) return StudyMerge::run(args.mid(1));
    if (!p.parse(QStringList{"hsmc-cli study"} + args)) return usage(p.errorText());
    if (p.isSet("help")) return Console::out(p.helpText()) ? kExitOk : kExitIo;
    if (p.isSet(listOpt)) {
        if (!p.positionalArguments().isEmpty()) return usage("--list takes no study file");
        return Console::out(io::builtInStudies().join('\n') + '\n') ? kExitOk : kExitIo;
    }
    if (p.positionalArguments().size() != 1)
        return usage(p.positionalArguments().isEmpty() ? QStringLiteral("a study file is required")
                                                       : "unexpected argument '" + p.positionalArguments().at(1) + "'");
    if (!p.isSet(outOpt) || p.value(outOpt).isEmpty()) return usage("--out DIR is required");
    int threads = 0;
    if (p.isSet(threadsOpt)) {
        const auto v = OptionValues::whole(p.value(threadsOpt), 1, 256);
        if (!v) return usage("--threads: '" + p.value(threadsOpt) + "' is not a whole number from 1 to 256");
        threads = static_cast<int>(*v);
    }

    const auto loaded = io::loadStudy(p.positionalArguments().first());
    if (!loaded.study) return fail(kExitUsage, loaded.error + QStringLiteral(" (nothing written)"));
    const io::StudyDocument& doc = *loaded.study;
    const QString metricId = p.isSet(metricOpt) ? p.value(metricOpt) : doc.colourBy;
    const auto metric = core::metricFromId(metricId.toStdString());
    if (!metric) return usage("--metric: '" + metricId + "' is not a metric of a study");

    const int modes = (p.isSet(cellOpt) ? 1 : 0) + (p.isSet(shardOpt) ? 1 : 0) + (p.isSet(missingOpt) ? 1 : 0);
    if (modes > 1) return usage("--cell, --shard and --missing-shards exclude one another");
    if (p.isSet(shardOpt)) {
        QString why;
        const auto id = StudyShards::parse(p.value(shardOpt), &why);
        if (!id) return usage(why);
        return StudyShards::run(doc, p.value(outOpt), *id, threads);
    }
    if (p.isSet(missingOpt)) {
        const auto n = OptionValues::whole(p.value(missingOpt), 1, static_cast<long long>(core::kMaxStudyCells));
        if (!n)
            return usage(QStringLiteral("--missing-shards: '%1' is not a whole number of shards from 1 to %2")
                             .arg(p.value(missingOpt))
                             .arg(core::kMaxStudyCells));
        return StudyShards::printMissing(doc, p.value(outOpt), *n);
    }
    if (p.isSet(cellOpt)) {
        if (p.isSet(threadsOpt)) return usage("--cell runs one cell on one thread: --threads does not apply");
        const auto count = static_cast<long long>(core::cellCount(doc.spec));
        const auto v = OptionValues::whole(p.value(cellOpt), 0, count - 1);
        if (!v)
            return usage(QStringLiteral("--cell: '%1' is not a cell of this study (0 to %2)")
                             .arg(p.value(cellOpt))
                             .arg(count - 1));
        return writeCell(doc, static_cast<std::size_t>(*v), p.value(outOpt));
    }
    return runStudy(doc, p.value(outOpt), threads, *metric);
}

}  // namespace hsmc::app
