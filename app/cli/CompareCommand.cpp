// SPDX-License-Identifier: MIT
#include "CompareCommand.h"

#include "QtText.h"

#include "CliCommands.h"
#include "Console.h"
#include "StopSignals.h"

#include "Preset.h"
#include "SafeFile.h"
#include "batch/ControllerComparison.h"
#include "control/ControllerKind.h"
#include "plants/PlantRegistry.h"
#include "sim/Scenario.h"

#include <QCommandLineParser>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#ifdef HSMC_CLI_HAVE_REPORT
#include "report/ComparisonReport.h"
#endif

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace hsmc::app {

namespace {

constexpr int kExitStopped = 130;

using io::qs;

// --controllers a,b,…: known ids, each once; empty means every controller, in menu order.
bool readControllers(const QString& text, std::vector<std::string>& ids, QString& error)
{
    if (text.isNull()) {
        for (const auto& k : core::controllerKinds()) ids.emplace_back(k.id);
        return true;
    }
    std::set<std::string> seen;
    for (const QString& item : text.split(',')) {
        const std::string id = item.trimmed().toStdString();
        if (!core::findControllerKind(id)) {
            error = "--controllers: '" + item.trimmed() +
                    "' is not a controller (known: " + qs(core::controllerIdList()) + ")";
            return false;
        }
        if (!seen.insert(id).second) {
            error = "--controllers: '" + qs(id) + "' is given twice; give each controller once";
            return false;
        }
        ids.push_back(id);
    }
    return true;
}

}  // namespace

bool wantsCompare(const QStringList& args)
{
    return !args.isEmpty() && args.first() == QLatin1String("compare");
}

int cmdCompare(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        "Compare the controllers: run one scenario — the plant's default case (the paper's gains, x0,\n"
        "duration and disturbance), or a preset — under each controller, every one on its own copy of the\n"
        "plant from the same x0 and with the same disturbance, and write into DIR comparison.md (a metrics\n"
        "table: settling time, IAE of each position, peak |u|, integral of u², chattering, whether it fell),\n"
        "comparison.csv (the same at full precision) and figures of each position and of u against time,\n"
        "every controller overlaid in its colour (PNG and SVG). A controller that falls or diverges is a\n"
        "row that says so. Each row is what 'hsmc-cli run --controller ID' measures on the same scenario.\n\n"
        "Progress goes to standard error, one line per run: '[done/total] what' (text), or one JSON\n"
        "object per line {\"done\", \"total\", \"what\"} ending with {\"status\", \"out\", \"message\"} (json).\n"
        "Ctrl+C stops: nothing is written, exit code 130.");
    p.addHelpOption();
    QCommandLineOption outOpt{"out", "Output directory (required; created if missing).", "DIR"};
    QCommandLineOption plantOpt{"plant",
                                "The plant whose default case runs (default pendubot): " +
                                    [] {
                                        QStringList ids;
                                        for (const auto& e : core::plantRegistry()) ids << qs(e.id);
                                        return ids.join(", ");
                                    }() +
                                    ".",
                                "P", "pendubot"};
    QCommandLineOption presetOpt{"preset", "Run this preset's scenario instead (a file or :/presets/NAME.json).",
                                 "FILE"};
    QCommandLineOption controllersOpt{
        "controllers", "Which controllers, comma-separated (default every one: " + qs(core::controllerIdList()) + ").",
        "a,b,…"};
    QCommandLineOption noSvgOpt{"no-svg", "Write PNG figures only."};
    QCommandLineOption progressOpt{"progress", "Progress on standard error: text (default), json or none.", "FORM",
                                   "text"};
    QCommandLineOption quietOpt{"quiet", "No progress on standard error (the same as --progress none)."};
    p.addOptions({outOpt, plantOpt, presetOpt, controllersOpt, noSvgOpt, progressOpt, quietOpt});
    auto usage = [&](const QString& m) {
        Console::err("hsmc-cli: " + m + "\nTry 'hsmc-cli compare --help'.\n");
        return kExitUsage;
    };
    if (!p.parse(QStringList{"hsmc-cli compare"} + args)) return usage(p.errorText());
    if (p.isSet("help")) return Console::out(p.helpText()) ? kExitOk : kExitIo;
    if (!p.positionalArguments().isEmpty())
        return usage("unexpected argument '" + p.positionalArguments().first() + "'");
    if (!p.isSet(outOpt) || p.value(outOpt).isEmpty()) return usage("--out DIR is required");
    const QString form = p.isSet(quietOpt) ? QStringLiteral("none") : p.value(progressOpt);
    if (form != "text" && form != "json" && form != "none")
        return usage("--progress: '" + form + "' is not text, json or none");
    if (p.isSet(quietOpt) && p.isSet(progressOpt) && p.value(progressOpt) != "none")
        return usage("--quiet and --progress " + p.value(progressOpt) + " together: give one");
    std::vector<std::string> ids;
    QString error;
    if (!readControllers(p.isSet(controllersOpt) ? p.value(controllersOpt) : QString(), ids, error))
        return usage(error);

    core::Scenario s;
    core::EventLog events;
    if (p.isSet(presetOpt)) {
        if (p.isSet(plantOpt)) return usage("--plant and --preset together: the preset names its plant");
        const QString path = p.value(presetOpt);
        auto loaded = io::loadPreset(path);
        if (!loaded.ok())
            return usage(loaded.error.contains(path) ? "--preset: " + loaded.error
                                                     : "--preset " + path + ": " + loaded.error);
        if (!loaded.note.isEmpty()) Console::err("hsmc-cli: note: " + path + ": " + loaded.note + '\n');
        s = std::move(*loaded.scenario);
        events = std::move(loaded.events);
    } else {
        try {
            s = core::Scenario::paper(p.value(plantOpt).toStdString());
        } catch (const std::invalid_argument& e) {
            return usage("--plant: " + QString::fromUtf8(e.what()));
        }
    }
    if (auto why = core::validate(s)) return usage(qs(*why));

#ifndef HSMC_CLI_HAVE_REPORT
    Console::err(
        "hsmc-cli: compare needs the GUI build (configure with -DHSMC_BUILD_GUI=ON): its figures are Qwt "
        "plots\n");
    return kExitUsage;
#else
    QTextStream err(stderr);
    auto json = [&](const QJsonObject& obj) {
        err << QString::fromUtf8(QJsonDocument(obj).toJson(QJsonDocument::Compact)) << '\n';
        err.flush();
    };
    const QString out = p.value(outOpt);
    const int total = static_cast<int>(ids.size()) + 1;  // the runs, then the files
    auto step = [&](int done, const QString& what) {
        if (form == "text") {
            err << QString("[%1/%2] %3\n").arg(done, 2).arg(total).arg(what);
            err.flush();
        } else if (form == "json") {
            json({{"done", done}, {"total", total}, {"what", what}});
        }
    };
    auto finish = [&](const char* status, const QString& message, int code) {
        if (form == "json") json({{"status", status}, {"out", out}, {"message", message}});
        if (code != kExitOk) Console::err("hsmc-cli: " + message + '\n');
        return code;
    };

    StopSignals stop;
    core::ComparisonOptions options;
    options.events = &events;
    options.cancel = &StopSignals::flag();
    options.progress = [&](std::size_t done, std::size_t, const core::ComparisonRun& run) {
        const auto& r = run.result;
        step(static_cast<int>(done), "ran " + qs(core::controllerKind(run.controller).displayName) +
                                         (r.finished() ? QString(" to %1 s").arg(r.tEnd) : ": " + qs(r.message)));
    };
    auto runs = core::compareControllers(s, ids, options);
    if (StopSignals::flag().load()) return finish("cancelled", "compare stopped: nothing written", kExitStopped);

    QStringList cmd{"hsmc-cli", "compare"};
    for (QString a : args) cmd << (a.contains(' ') ? '"' + a + '"' : a);
    const report::ComparisonReport rep(s, std::move(runs), cmd.join(' '));
    if (!QDir().mkpath(out)) return finish("failed", "cannot create the folder " + out, kExitIo);
    const auto figures = rep.figures();
    const report::FigureSize size;
    const QDir dir(out);
    std::vector<std::pair<QString, QByteArray> > files{{"comparison.md", rep.markdown(figures).toUtf8()},
                                                       {"comparison.csv", rep.csv()}};
    for (const auto& f : figures) {
        files.emplace_back(f.baseName + ".png", report::renderFigurePng(f.spec, size));
        if (!p.isSet(noSvgOpt)) files.emplace_back(f.baseName + ".svg", report::renderFigureSvg(f.spec, size));
    }
    for (const auto& [name, bytes] : files)
        if (!io::writeFileAtomically(dir.filePath(name), bytes, &error)) return finish("failed", error, kExitIo);
    step(total, QString("wrote %1 files").arg(files.size()));

    // The table on standard output, as the page shows it.
    QString text;
    QTextStream o(&text);
    const QStringList header = rep.header();
    o << header.join(" | ") << '\n';
    for (const auto& row : rep.rows()) o << row.join(" | ") << '\n';
    o << "wrote " << files.size() << " files to " << out << " (table: " << dir.filePath("comparison.md") << ")\n";
    o.flush();
    finish("succeeded", QString(), kExitOk);
    return Console::out(text) ? kExitOk : kExitIo;
#endif
}

}  // namespace hsmc::app
