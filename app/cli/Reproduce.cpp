// SPDX-License-Identifier: MIT
#include "Reproduce.h"

#include "CliCommands.h"
#include "Console.h"
#include "OptionValues.h"

#include <QCommandLineParser>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#ifdef HSMC_CLI_HAVE_REPORT
#include "report/ReproductionRunner.h"

#include <QEventLoop>
#endif

#include <cmath>

namespace hsmc::app {

bool wantsReproduce(const QStringList& args)
{
    return !args.isEmpty() && args.first() == QLatin1String("reproduce");
}

int cmdReproduce(const QStringList& args)
{
    QTextStream err(stderr);
    QCommandLineParser p;
    p.setApplicationDescription(
        "Reproduce the paper: run its cases (the eight built-in presets: Pendubot and cart double pendulum,\n"
        "k1 = 0.01 and k1 = 5, default settings and paper-like settings), and write into DIR the figures\n"
        "equivalent to the paper's Figures 7–13 and 15–23 (PNG and SVG), the CSV trace of every run and\n"
        "report.md / report.html: metrics per case and, for every claim of the paper, whether this run\n"
        "reproduces it by a stated numeric criterion, judged on the disturbance seeds 1-5 and, where it\n"
        "fails, on a grid of mismatch term x S_scale; claims.json: the same verdicts with their numbers.\n\n"
        "Progress goes to standard error, one line per step: '[done/total] what' (text), or one JSON\n"
        "object per line {\"done\", \"total\", \"what\"} ending with {\"status\", \"out\", \"report\",\n"
        "\"message\"} (json).");
    p.addHelpOption();
    QCommandLineOption outOpt{"out", "Output directory (required; created if missing).", "DIR"};
    QCommandLineOption scaleOpt{"duration-scale", "Run each case for its paper duration × X (0 < X ≤ 100, default 1).",
                                "X"};
    QCommandLineOption shortOpt{"short",
                                "Quick look: the same as --duration-scale 0.2 (verdicts then do not judge the paper)."};
    QCommandLineOption widthOpt{"width", "Figure width in pixels (default 1800).", "PX"};
    QCommandLineOption heightOpt{"height", "Figure height in pixels (default 700).", "PX"};
    QCommandLineOption noSvgOpt{"no-svg", "Write PNG figures only."};
    QCommandLineOption progressOpt{"progress", "Progress on standard error: text (default), json or none.", "FORM",
                                   "text"};
    QCommandLineOption quietOpt{"quiet", "No progress on standard error (the same as --progress none)."};
    p.addOptions({outOpt, scaleOpt, shortOpt, widthOpt, heightOpt, noSvgOpt, progressOpt, quietOpt});
    auto usage = [&](const QString& m) {
        Console::err("hsmc-cli: " + m + "\nTry 'hsmc-cli reproduce --help'.\n");
        return kExitUsage;
    };
    if (!p.parse(QStringList{"hsmc-cli reproduce"} + args)) return usage(p.errorText());
    if (p.isSet("help")) return Console::out(p.helpText()) ? kExitOk : kExitIo;
    if (!p.positionalArguments().isEmpty())
        return usage("unexpected argument '" + p.positionalArguments().first() + "'");
    if (!p.isSet(outOpt) || p.value(outOpt).isEmpty()) return usage("--out DIR is required");
    if (p.isSet(scaleOpt) && p.isSet(shortOpt)) return usage("--short and --duration-scale together: give one");
    const QString form = p.isSet(quietOpt) ? QStringLiteral("none") : p.value(progressOpt);
    if (form != "text" && form != "json" && form != "none")
        return usage("--progress: '" + form + "' is not text, json or none");
    if (p.isSet(quietOpt) && p.isSet(progressOpt) && p.value(progressOpt) != "none")
        return usage("--quiet and --progress " + p.value(progressOpt) + " together: give one");

#ifndef HSMC_CLI_HAVE_REPORT
    err << "hsmc-cli: reproduce needs the GUI build (configure with -DHSMC_BUILD_GUI=ON): its figures are Qwt plots\n";
    return kExitUsage;
#else
    report::ReproduceOptions o;
    o.outDir = p.value(outOpt);
    if (p.isSet(shortOpt)) o.durationScale = report::kShortDurationScale;
    if (p.isSet(scaleOpt)) {
        const auto v = OptionValues::number(p.value(scaleOpt));
        if (!v || *v <= 0.0 || *v > 100.0)
            return usage("--duration-scale: '" + p.value(scaleOpt) + "' is not a number > 0 and at most 100");
        o.durationScale = *v;
    }
    auto pixels = [&](const QCommandLineOption& opt, int& into) {
        if (!p.isSet(opt)) return true;
        const auto v = OptionValues::whole(p.value(opt), 200, 10000);
        if (!v) return false;
        into = static_cast<int>(*v);
        return true;
    };
    if (!pixels(widthOpt, o.figureSize.widthPx))
        return usage("--width: '" + p.value(widthOpt) + "' is not 200…10000 pixels");
    if (!pixels(heightOpt, o.figureSize.heightPx))
        return usage("--height: '" + p.value(heightOpt) + "' is not 200…10000 pixels");
    o.svg = !p.isSet(noSvgOpt);
    QStringList cmd{"hsmc-cli", "reproduce"};
    cmd += args;
    for (auto& a : cmd)
        if (a.contains(' ')) a = '"' + a + '"';
    o.command = cmd.join(' ');

    auto json = [&](const QJsonObject& obj) {
        err << QString::fromUtf8(QJsonDocument(obj).toJson(QJsonDocument::Compact)) << '\n';
        err.flush();
    };
    report::ReproductionRunner runner;
    QEventLoop loop;
    report::ReproductionResult result;
    QObject::connect(&runner, &report::ReproductionRunner::progress, &runner,
                     [&](int done, int total, const QString& what) {
                         if (form == "text") {
                             err << QString("[%1/%2] %3\n").arg(done, 3).arg(total).arg(what);
                             err.flush();
                         } else if (form == "json") {
                             json({{"done", done}, {"total", total}, {"what", what}});
                         }
                     });
    QObject::connect(&runner, &report::ReproductionRunner::finished, &loop, [&](const report::ReproductionResult& r) {
        result = r;
        loop.quit();
    });
    runner.start(o);
    loop.exec();

    using Status = report::ReproductionResult::Status;
    if (form == "json") {
        const char* status = result.status == Status::Succeeded   ? "succeeded"
                             : result.status == Status::Cancelled ? "cancelled"
                                                                  : "failed";
        json({{"status", status},
              {"out", result.outDir},
              {"report", result.reportPath},
              {"claims", result.claimsPath},
              {"message", result.message}});
    }
    if (!result.succeeded()) {
        err << "hsmc-cli: " << result.message << '\n';
        return result.failure == report::ReproductionResult::Failure::BadOptions ? kExitUsage : kExitIo;
    }
    QString text;
    QTextStream out(&text);
    out << "wrote " << result.files.size() << " files to " << o.outDir << " (report: " << o.outDir << "/report.md)\n";
    for (const auto& s : result.settings) {
        out << s.id << ":\n";
        for (const auto& c : result.claims.claims)
            if (c.setting == s.id) out << "  " << c.spec().id << " " << c.verdict.text() << '\n';
    }
    for (const auto& w : result.warnings) err << "hsmc-cli: warning: " << w << '\n';
    out.flush();
    return Console::out(text) ? kExitOk : kExitIo;
#endif
}

}  // namespace hsmc::app
