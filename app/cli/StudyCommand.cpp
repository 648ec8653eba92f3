// SPDX-License-Identifier: MIT
#include "StudyCommand.h"

#include "CliCommands.h"
#include "Console.h"
#include "OptionValues.h"
#include "SlurmCommands.h"
#include "StopSignals.h"
#include "StudyPartialFile.h"
#include "StudyProgress.h"
#include "StudyRunsCsv.h"
#include "StudySummaryFiles.h"
#include "TraceRun.h"

#include "BoundedReader.h"
#include "Preset.h"
#include "SafeFile.h"
#include "StudyFile.h"

#include "control/ControllerKind.h"
#include "study/StudyStats.h"

#ifdef HSMC_CLI_HAVE_STUDYPLOT
#include "study/StudyFigures.h"
#endif

#include <QCommandLineParser>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>

#include <map>
#include <vector>

namespace hsmc::app {

namespace {

QString qs(std::string_view s)
{
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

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

struct Output {
    QString name;
    QByteArray bytes;
};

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
    const auto prefixes = StudyRunsCsv::lanePrefixes(s);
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

// The files a finished study leaves in DIR, in the order they are written.
std::vector<Output> finalFiles(const io::StudyDocument& doc, const QByteArray& canonical,
                               const std::vector<core::CellResult>& results, core::StudyMetric metric)
{
    const core::StudySpec& s = doc.spec;
    std::vector<Output> files;
    QByteArray runs = StudyRunsCsv::header(s);
    for (const auto& c : results) runs += StudyRunsCsv::row(s, c);
    files.push_back({QStringLiteral("runs.csv"), runs});
    const core::StudySummary summary = core::summarise(results);
    files.push_back({QStringLiteral("summary.json"), StudySummaryFiles::json(s, summary)});
    files.push_back({QStringLiteral("summary.md"), StudySummaryFiles::markdown(s, summary)});
    files.push_back({QStringLiteral("summary.html"), StudySummaryFiles::html(s, summary)});
#ifdef HSMC_CLI_HAVE_STUDYPLOT
    if (s.form == core::StudyForm::Grid) {
        std::vector<core::StudyMetric> maps{core::StudyMetric::Success};
        if (metric != core::StudyMetric::Success) maps.push_back(metric);
        for (const auto m : maps) {
            const QString stem = QStringLiteral("map-") + qs(core::metricId(m));
            files.push_back({stem + ".png", ui::StudyFigures::mapPng(s, results, m)});
            files.push_back({stem + ".svg", ui::StudyFigures::mapSvg(s, results, m)});
        }
    } else {
        files.push_back({QStringLiteral("distributions.png"), ui::StudyFigures::distributionsPng(s, results)});
        files.push_back({QStringLiteral("distributions.svg"), ui::StudyFigures::distributionsSvg(s, results)});
    }
#else
    (void)metric;
#endif
    files.push_back({QStringLiteral("study.json"), canonical});
    return files;
}

int runStudy(const io::StudyDocument& doc, const QString& dirPath, int threads, core::StudyMetric metric)
{
    const core::StudySpec& s = doc.spec;
    const QByteArray canonical = io::studyToJson(doc);
    const QByteArray hash = QCryptographicHash::hash(canonical, QCryptographicHash::Sha256).toHex();
    const QDir dir(dirPath);

    // Results of another study in DIR are never overwritten or mixed with these.
    const QString studyJson = dir.filePath(QStringLiteral("study.json"));
    if (QFileInfo::exists(studyJson)) {
        io::BoundedReader::Limits limits;
        limits.maxBytes = io::kMaxStudyBytes + io::kMaxPresetBytes;
        limits.what = QStringLiteral("a study");
        QString error;
        const auto old = io::BoundedReader::read(studyJson, limits, &error);
        if (!old || *old != canonical)
            return fail(kExitUsage,
                        QStringLiteral("%1 holds the results of a different study (its study.json is not this "
                                       "one); nothing was changed — choose another --out folder")
                            .arg(dirPath));
    }
    if (!QDir().mkpath(dirPath)) return fail(kExitIo, QStringLiteral("cannot create the folder %1").arg(dirPath));

    StudyPartialFile partial;
    QString error;
    bool different = false;
    if (!partial.open(dir.filePath(QStringLiteral("runs.partial.csv")), s, hash, &error, &different))
        return fail(
            different ? kExitUsage : kExitIo,
            error + (different ? QStringLiteral("; nothing was changed — choose another --out folder") : QString()));

    const std::size_t total = core::cellCount(s);
    std::map<std::size_t, core::CellResult> all = partial.done();
    std::vector<std::size_t> todo;
    for (const std::size_t i : core::coarseToFine(s))
        if (!all.count(i)) todo.push_back(i);
    if (!all.empty())
        Console::err(
            QStringLiteral("hsmc-cli: resuming: %1 of %2 cells were already done\n").arg(all.size()).arg(total));

    bool writeFailed = false;
    std::vector<core::CellResult> fresh;
    {
        StopSignals stopSignals;
        std::atomic<bool>& stop = StopSignals::flag();
        StudyProgress progress(total, all.size());
        core::StudyRunOptions options;
        options.threads = threads;
        options.cancel = &stop;
        options.progress = [&](std::size_t done, std::size_t, const core::CellResult& cell) {
            if (!writeFailed && !partial.append(cell)) {
                writeFailed = true;
                stop.store(true);  // nothing more is worth computing if it cannot be kept
            }
            progress.update(done);
        };
        fresh = core::runCells(s, todo, options);
        progress.finish();
    }
    if (writeFailed) return fail(kExitIo, QStringLiteral("the cells could not be recorded: ") + partial.errorString());
    for (auto& c : fresh) all.emplace(c.index, std::move(c));
    if (all.size() < total)
        return fail(kExitInterrupted, QStringLiteral("interrupted: %1 of %2 cells done and kept in %3; run the same "
                                                     "command again to continue")
                                          .arg(all.size())
                                          .arg(total)
                                          .arg(dir.filePath(QStringLiteral("runs.partial.csv"))));

    std::vector<core::CellResult> results;
    results.reserve(all.size());
    for (auto& [index, cell] : all) results.push_back(std::move(cell));
    for (const Output& f : finalFiles(doc, canonical, results, metric))
        if (!io::writeFileAtomically(dir.filePath(f.name), f.bytes, &error)) return fail(kExitIo, error);
    if (!partial.remove())
        Console::err(QStringLiteral("hsmc-cli: warning: %1 could not be removed\n").arg(partial.errorString()));

    const core::StudySummary summary = core::summarise(results);
    QString text = QStringLiteral("%1 cells; wrote runs.csv, summary.md and the rest to %2\n").arg(total).arg(dirPath);
    for (std::size_t l = 0; l < summary.success.size(); ++l) {
        const auto& r = summary.success[l];
        text += QStringLiteral("  %1: %2 of %3 succeeded (Wilson 95 %: %4–%5)\n")
                    .arg(qs(core::controllerKind(s.base.lanes[l].controller).displayName))
                    .arg(r.successes)
                    .arg(r.n)
                    .arg(r.wilson95.lo, 0, 'f', 3)
                    .arg(r.wilson95.hi, 0, 'f', 3);
    }
    return Console::out(text) ? kExitOk : kExitIo;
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
        "Run a robustness study: the study file SPEC varies a base scenario over a grid of one or two\n"
        "variables, or over random draws (Monte-Carlo); every cell runs each controller side by side on\n"
        "the same draw. Writes into DIR: runs.csv (one row per cell), summary.json, summary.md and\n"
        "summary.html (success rates with Wilson 95 % intervals, McNemar's test, quantiles of each metric\n"
        "and of the paired difference with the Wilcoxon signed-rank test), map-success and map-METRIC\n"
        "(grid) or distributions (Monte-Carlo) as PNG and SVG, and study.json (the study as run).\n\n"
        "Ctrl+C stops after the cells in progress; what is done is kept in DIR/runs.partial.csv and the\n"
        "same command continues from there (exit code 130 when stopped). The built-in studies are\n"
        "':/studies/NAME.json'; 'hsmc-cli study --list' lists them.");
    p.addHelpOption();
    p.addPositionalArgument("SPEC", "The study file (a path or :/studies/NAME.json).");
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
    p.addOptions({outOpt, threadsOpt, metricOpt, cellOpt, listOpt});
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
