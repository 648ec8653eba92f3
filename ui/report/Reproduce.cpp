// SPDX-License-Identifier: MIT
#include "Reproduce.h"

#include "Preset.h"
#include "TraceExport.h"
#include "batch/RunAndMeasure.h"
#include "metrics/Metrics.h"
#include "sim/Scenario.h"

#include <QDir>
#include <QFileInfo>
#include <QFuture>
#include <QTextDocument>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>
#include <exception>

namespace hsmc::report {

namespace {

struct SettingDef {
    const char* id;     // directory and report name
    const char* title;  // for people
    const char* presetInfix;
};
constexpr SettingDef kSettings[] = {
    {"default", "default settings (mismatch term sgn, S_scale = 1)", "paper"},
    {"paper-like", "paper-like settings (mismatch term none, S_scale = 0.001)", "paper-like"},
};

struct PlantDef {
    const char* id;
    const char* title;
    double zoomFrom, zoomTo;  // s, the paper's zoom window
};
constexpr PlantDef kPlants[] = {
    {"pendubot", "Pendubot", 2.0, 3.0},
    {"cart-double-pendulum", "Cart double inverted pendulum", 4.0, 5.0},
};
constexpr double kK1[] = {0.01, 5.0};

QString k1Text(double k1)
{
    return k1 < 1.0 ? QStringLiteral("0.01") : QStringLiteral("5");
}

QString presetName(const SettingDef& s, const PlantDef& p, double k1)
{
    return QString("%1-%2-k1-%3").arg(p.id, s.presetInfix, k1Text(k1));
}

// One side-by-side run: HRSMC and HRFSMC with one k1.
struct Run {
    int setting = 0, plant = 0, k1 = 0;
    core::Scenario scenario;
    std::vector<core::Sample> hrsmc, hrfsmc;
    core::Metrics mHrsmc, mHrfsmc;
    QString stopped;  // why the run stopped early, if it did
};

void simulate(Run& r)
{
    const auto rows = static_cast<std::size_t>(std::llround(r.scenario.duration / r.scenario.sim.ts)) + 1;
    r.hrsmc.reserve(rows);
    r.hrfsmc.reserve(rows);
    core::RunOptions options;
    options.sink = [&](std::uint64_t, std::span<const core::Sample> s) {
        r.hrsmc.push_back(s[0]);
        r.hrfsmc.push_back(s[1]);
    };
    const core::RunResult result = core::runAndMeasure(r.scenario, options);
    if (result.lanes.size() == 2) {
        r.mHrsmc = result.lanes[0];
        r.mHrfsmc = result.lanes[1];
    }
    if (!result.finished()) r.stopped = QString::fromStdString(result.message);
}

// What a figure shows.
enum class Quantity { Link1, Link2, Theta1, Theta2, Cart, Input };
enum class Lanes { HrsmcAndSmall, HrsmcOnly, SmallOnly, HrsmcAndLarge };

struct FigureDef {
    int number;
    int plant;  // index into kPlants
    Quantity quantity;
    Lanes lanes;
};
constexpr FigureDef kFigures[] = {
    {7, 0, Quantity::Link1, Lanes::HrsmcAndSmall},   {8, 0, Quantity::Link2, Lanes::HrsmcAndSmall},
    {9, 0, Quantity::Input, Lanes::HrsmcOnly},       {10, 0, Quantity::Input, Lanes::SmallOnly},
    {11, 0, Quantity::Link1, Lanes::HrsmcAndLarge},  {12, 0, Quantity::Link2, Lanes::HrsmcAndLarge},
    {13, 0, Quantity::Input, Lanes::HrsmcAndLarge},  {15, 1, Quantity::Theta1, Lanes::HrsmcAndSmall},
    {16, 1, Quantity::Theta2, Lanes::HrsmcAndSmall}, {17, 1, Quantity::Cart, Lanes::HrsmcAndSmall},
    {18, 1, Quantity::Input, Lanes::HrsmcOnly},      {19, 1, Quantity::Input, Lanes::SmallOnly},
    {20, 1, Quantity::Theta1, Lanes::HrsmcAndLarge}, {21, 1, Quantity::Theta2, Lanes::HrsmcAndLarge},
    {22, 1, Quantity::Cart, Lanes::HrsmcAndLarge},   {23, 1, Quantity::Input, Lanes::HrsmcAndLarge},
};

double value(const core::Sample& s, Quantity q)
{
    switch (q) {
        case Quantity::Link1:
            return s.x[0];  // x1 = q1 − π/2
        case Quantity::Link2:
            return s.x[2];  // x3 = q2
        case Quantity::Theta1:
            return s.x[2];  // x3 = θ1
        case Quantity::Theta2:
            return s.x[0] + s.x[2];  // θ2 = x1 + x3
        case Quantity::Cart:
            return s.x[4];  // x5
        case Quantity::Input:
            return s.control.u;
    }
    return 0.0;
}

const char* quantityKey(Quantity q)
{
    switch (q) {
        case Quantity::Link1:
            return "link1";
        case Quantity::Link2:
            return "link2";
        case Quantity::Theta1:
            return "theta1";
        case Quantity::Theta2:
            return "theta2";
        case Quantity::Cart:
            return "cart";
        case Quantity::Input:
            return "u";
    }
    return "";
}

QString quantityTitle(Quantity q)
{
    switch (q) {
        case Quantity::Link1:
            return QStringLiteral("link 1 angle q1 − π/2 [rad]");
        case Quantity::Link2:
            return QStringLiteral("link 2 angle q2 [rad]");
        case Quantity::Theta1:
            return QStringLiteral("pendulum 1 angle θ1 [rad]");
        case Quantity::Theta2:
            return QStringLiteral("pendulum 2 angle θ2 [rad]");
        case Quantity::Cart:
            return QStringLiteral("cart position x [m]");
        case Quantity::Input:
            return QStringLiteral("control u [N·m]");
    }
    return {};
}

QString quantityCaption(Quantity q, int plant)
{
    switch (q) {
        case Quantity::Link1:
            return QStringLiteral("angle of link 1");
        case Quantity::Link2:
            return QStringLiteral("angle of link 2");
        case Quantity::Theta1:
            return QStringLiteral("angle of pendulum 1");
        case Quantity::Theta2:
            return QStringLiteral("angle of pendulum 2");
        case Quantity::Cart:
            return QStringLiteral("cart position");
        case Quantity::Input:
            return plant == 0 ? QStringLiteral("torque on link 1") : QStringLiteral("force on the cart");
    }
    return {};
}

QString lanesKey(Lanes l)
{
    switch (l) {
        case Lanes::HrsmcAndSmall:
            return QStringLiteral("k1-0.01");
        case Lanes::HrsmcOnly:
            return QStringLiteral("hrsmc");
        case Lanes::SmallOnly:
            return QStringLiteral("hrfsmc-k1-0.01");
        case Lanes::HrsmcAndLarge:
            return QStringLiteral("k1-5");
    }
    return {};
}

QString lanesCaption(Lanes l)
{
    switch (l) {
        case Lanes::HrsmcAndSmall:
            return QStringLiteral("HRSMC vs HRFSMC, k1 = 0.01");
        case Lanes::HrsmcOnly:
            return QStringLiteral("HRSMC");
        case Lanes::SmallOnly:
            return QStringLiteral("HRFSMC, k1 = 0.01");
        case Lanes::HrsmcAndLarge:
            return QStringLiteral("HRSMC vs HRFSMC, k1 = 5");
    }
    return {};
}

QString figureBase(const FigureDef& f)
{
    return QString("fig%1_%2_%3_%4")
        .arg(f.number, 2, 10, QChar('0'))
        .arg(kPlants[f.plant].id, quantityKey(f.quantity), lanesKey(f.lanes));
}

FigureSeries series(const std::vector<core::Sample>& rows, Quantity q, const QString& label, const QColor& color)
{
    FigureSeries s;
    s.label = label;
    s.color = color;
    s.t.reserve(static_cast<qsizetype>(rows.size()));
    s.y.reserve(static_cast<qsizetype>(rows.size()));
    for (const auto& r : rows) {
        s.t.push_back(r.t);
        s.y.push_back(value(r, q));
    }
    return s;
}

std::optional<QString> checkOptions(const ReproduceOptions& o)
{
    if (o.outDir.trimmed().isEmpty()) return QStringLiteral("--out: an output directory is required");
    if (!std::isfinite(o.durationScale) || o.durationScale <= 0.0 || o.durationScale > 100.0)
        return QString("--duration-scale: must be a number > 0 and at most 100, got %1").arg(o.durationScale);
    const auto& f = o.figureSize;
    if (f.widthPx < 200 || f.widthPx > 10000 || f.heightPx < 150 || f.heightPx > 10000)
        return QString("figure size %1×%2 px: each side must be 200…10000 px (height ≥ 150)")
            .arg(f.widthPx)
            .arg(f.heightPx);
    if (!std::isfinite(f.dpi) || f.dpi < 30.0 || f.dpi > 1200.0)
        return QString("figure DPI must be 30…1200, got %1").arg(f.dpi);
    return std::nullopt;
}

QString cell(double v, int decimals)
{
    return std::isnan(v) ? QStringLiteral("—") : QString::number(v, 'f', decimals);
}

QString commandFor(const ReproduceOptions& o)
{
    if (!o.command.isEmpty()) return o.command;
    QString c = "hsmc-cli reproduce --out " + o.outDir;
    if (o.durationScale != 1.0) c += " --duration-scale " + QString::number(o.durationScale, 'g', 17);
    return c;
}

}  // namespace

QStringList expectedFiles(const ReproduceOptions& options)
{
    QStringList files;
    for (const auto& s : kSettings)
        for (const auto& p : kPlants)
            for (double k1 : kK1) files << QString("%1/%2.csv").arg(s.id, presetName(s, p, k1));
    for (const auto& s : kSettings) {
        for (const auto& f : kFigures) {
            files << QString("%1/%2.png").arg(s.id, figureBase(f));
            if (options.svg) files << QString("%1/%2.svg").arg(s.id, figureBase(f));
        }
    }
    files << "report.md"
          << "report.html";
    return files;
}

ReproduceResult reproduce(const ReproduceOptions& options, const ProgressCallback& progress)
{
    ReproduceResult result;
    if (auto why = checkOptions(options)) {
        result.error = ReproduceResult::Error::BadOptions;
        result.message = *why;
        return result;
    }
    auto ioError = [&](const QString& message) {
        result.error = ReproduceResult::Error::Io;
        result.message = message;
        return result;
    };

    // The output directory first: an unwritable one fails before minutes of work.
    const QDir out(options.outDir);
    for (const auto& s : kSettings) {
        const QString dir = out.filePath(QString::fromLatin1(s.id));
        if (!QDir().mkpath(dir) || !QFileInfo(dir).isDir())
            return ioError(
                QString("cannot create the output directory %1 (is a parent a file, or not writable?)").arg(dir));
        if (!QFileInfo(dir).isWritable()) return ioError(QString("the output directory %1 is not writable").arg(dir));
    }

    // The eight runs, from the built-in presets.
    std::vector<Run> runs;
    for (int si = 0; si < 2; ++si)
        for (int pi = 0; pi < 2; ++pi)
            for (int ki = 0; ki < 2; ++ki) {
                Run r;
                r.setting = si;
                r.plant = pi;
                r.k1 = ki;
                const QString path = ":/presets/" + presetName(kSettings[si], kPlants[pi], kK1[ki]) + ".json";
                auto loaded = io::loadPreset(path);
                if (!loaded.ok())
                    return ioError(QString("the built-in preset %1 cannot be read: %2").arg(path, loaded.error));
                r.scenario = *loaded.scenario;
                r.scenario.duration *= options.durationScale;
                runs.push_back(std::move(r));
            }

    const int figureFiles = static_cast<int>(std::size(kFigures)) * 2;
    const int total = static_cast<int>(runs.size()) * 2 + figureFiles + 1;
    int done = 0;
    auto step = [&](const QString& what) {
        ++done;
        if (progress) progress(done, total, what);
    };
    auto runTitle = [](const Run& r) {
        return QString("%1, %2, k1 = %3").arg(kPlants[r.plant].title, kSettings[r.setting].id, k1Text(kK1[r.k1]));
    };

    if (options.parallel) {
        std::vector<QFuture<void>> futures;
        for (auto& r : runs) futures.push_back(QtConcurrent::run([&r] { simulate(r); }));
        for (std::size_t i = 0; i < runs.size(); ++i) {
            futures[i].waitForFinished();
            step("simulated " + runTitle(runs[i]));
        }
    } else {
        for (auto& r : runs) {
            simulate(r);
            step("simulated " + runTitle(r));
        }
    }

    auto write = [&](const QString& rel, const QByteArray& bytes) -> bool {
        QString why;
        if (!io::writeFileAtomically(out.filePath(rel), bytes, &why)) {
            ioError(why.isEmpty() ? "cannot write " + out.filePath(rel) : why);
            return false;
        }
        result.files << rel;
        return true;
    };

    // Traces.
    for (const auto& r : runs) {
        const QString rel =
            QString("%1/%2.csv")
                .arg(kSettings[r.setting].id, presetName(kSettings[r.setting], kPlants[r.plant], kK1[r.k1]));
        io::PresetInfo info;
        info.name = QString("hsmc-cli reproduce: %1").arg(runTitle(r));
        QString why;
        const QByteArray csv = io::traceCsv(r.scenario, r.hrsmc, r.hrfsmc, &why, info);
        if (csv.isEmpty()) return ioError("cannot make the trace " + rel + ": " + why);
        if (!write(rel, csv)) return result;
        if (!r.stopped.isEmpty())
            result.warnings << QString("%1: the run stopped early: %2").arg(runTitle(r), r.stopped);
        step("wrote " + rel);
    }

    auto findRun = [&](int setting, int plant, int k1) -> const Run& {
        return runs[static_cast<std::size_t>(setting * 4 + plant * 2 + k1)];
    };

    // Figures.
    QStringList figureMarkdown[2];
    for (int si = 0; si < 2; ++si) {
        for (const auto& f : kFigures) {
            const PlantDef& p = kPlants[f.plant];
            const Run& small = findRun(si, f.plant, 0);
            const Run& large = findRun(si, f.plant, 1);
            FigureSpec spec;
            spec.title =
                QString("Fig. %1 — %2, %3: %4 (%5)")
                    .arg(f.number)
                    .arg(p.title, quantityCaption(f.quantity, f.plant), lanesCaption(f.lanes), kSettings[si].id);
            spec.yTitle = quantityTitle(f.quantity);
            if (f.quantity == Quantity::Input && f.plant == 1) spec.yTitle = QStringLiteral("control u [N]");
            // The paper's zoom window, scaled with a shortened run so that it stays inside it.
            const double zoomScale = std::min(1.0, options.durationScale);
            spec.zoomFrom = p.zoomFrom * zoomScale;
            spec.zoomTo = p.zoomTo * zoomScale;
            if (f.lanes != Lanes::SmallOnly)
                spec.series.push_back(series(small.hrsmc, f.quantity, "HRSMC", kHrsmcColor));
            if (f.lanes == Lanes::HrsmcAndSmall || f.lanes == Lanes::SmallOnly)
                spec.series.push_back(series(small.hrfsmc, f.quantity, "HRFSMC, k1 = 0.01", kHrfsmcSmallK1Color));
            if (f.lanes == Lanes::HrsmcAndLarge)
                spec.series.push_back(series(large.hrfsmc, f.quantity, "HRFSMC, k1 = 5", kHrfsmcLargeK1Color));
            const QString base = QString("%1/%2").arg(kSettings[si].id, figureBase(f));
            const QByteArray png = renderFigurePng(spec, options.figureSize);
            if (png.isEmpty()) return ioError("cannot render " + base + ".png");
            if (!write(base + ".png", png)) return result;
            if (options.svg && !write(base + ".svg", renderFigureSvg(spec, options.figureSize))) return result;
            figureMarkdown[si] << QString("![%1](%2.png)").arg(spec.title, base);
            step("drew " + base);
        }
    }

    // Verdicts.
    for (int si = 0; si < 2; ++si) {
        SettingOutcome o;
        o.id = QString::fromLatin1(kSettings[si].id);
        auto caseOf = [&](int plant) {
            CaseMetrics c;
            c.hrsmc = findRun(si, plant, 0).mHrsmc;
            c.hrfsmcK1Small = findRun(si, plant, 0).mHrfsmc;
            c.hrfsmcK1Large = findRun(si, plant, 1).mHrfsmc;
            return c;
        };
        o.metrics.pendubot = caseOf(0);
        o.metrics.cartDoublePendulum = caseOf(1);
        o.verdicts = judgeClaims(o.metrics);
        result.settings.push_back(std::move(o));
    }

    // The report.
    QString md;
    const QString command = commandFor(options);
    const auto& s0 = runs.front().scenario;
    md += "# HSMC Lab — reproduction of the paper's Figures 7–13 and 15–23\n\n";
    md += "Rerun with:\n\n```\n" + command + "\n```\n\n";
    md += QString(
              "Every case is a built-in preset (resources/presets), run for its paper duration × %1 "
              "(Pendubot %2 s, cart double pendulum %3 s); Ts = %4 s, %5 RK4 substeps, disturbance %6 "
              "with seed %7, the same for every run; HRSMC and HRFSMC run side by side on copies of the "
              "plant from the same x0 with the same disturbance sequence.\n\n")
              .arg(options.durationScale, 0, 'g', 6)
              .arg(findRun(0, 0, 0).scenario.duration, 0, 'g', 6)
              .arg(findRun(0, 1, 0).scenario.duration, 0, 'g', 6)
              .arg(s0.sim.ts, 0, 'g', 6)
              .arg(s0.sim.substeps)
              .arg(s0.sim.disturbance ? QString("d_i = %1·(2r − 1)").arg(s0.sim.amplitude, 0, 'g', 6) : QString("off"))
              .arg(s0.sim.seed);
    md += "| Setting | Mismatch term | S_scale | Presets |\n|---|---|---|---|\n";
    for (int si = 0; si < 2; ++si) {
        const auto& sc = findRun(si, 0, 0).scenario;
        QStringList names;
        for (int pi = 0; pi < 2; ++pi)
            for (int ki = 0; ki < 2; ++ki) names << "`" + presetName(kSettings[si], kPlants[pi], kK1[ki]) + ".json`";
        md += QString("| %1 | %2 | %3 | %4 |\n")
                  .arg(kSettings[si].id, QString::fromUtf8(core::toString(sc.lanes[1].params.mismatch).data()))
                  .arg(sc.lanes[1].params.sScale, 0, 'g', 6)
                  .arg(names.join(", "));
    }
    if (options.durationScale != 1.0)
        md +=
            "\n**Note:** the runs are shortened, so settling times are capped by the run length and the verdicts "
            "below do not judge the paper; rerun without --short / --duration-scale for that.\n";
    if (!result.warnings.isEmpty()) {
        md += "\n**Warnings:**\n\n";
        for (const auto& w : result.warnings) md += "- " + w + "\n";
    }

    md +=
        "\n## Verdicts\n\n"
        "What a faithful simulation of the method is expected to show (HSMC Lab's help: Reproducing the paper's "
        "figures): convergence and the ordering of speeds are reproduced; chattering is reduced, not removed, unless "
        "the mismatch term is `none` or "
        "`sat`; \"k1 = 5 chatters more\" only when the fuzzy input saturates early (S_scale ≈ 0.001).\n\n"
        "Settling time = the last time |x_j| is outside 2 % of its peak |x_j| (core Metrics); whole-plant "
        "settling = the largest over the position states.\n\n";
    md += "| Claim | default | paper-like |\n|---|---|---|\n";
    for (std::size_t c = 0; c < result.settings[0].verdicts.size(); ++c)
        md += QString("| %1 %2 | %3 | %4 |\n")
                  .arg(result.settings[0].verdicts[c].id, result.settings[0].verdicts[c].claim,
                       outcomeText(result.settings[0].verdicts[c].outcome),
                       outcomeText(result.settings[1].verdicts[c].outcome));
    for (const auto& o : result.settings) {
        md += "\n### " + o.id + "\n\n";
        for (const auto& v : o.verdicts)
            md += QString("- Verdict %1 (%2): **%3** — %4 Criterion: %5 Measured: %6.\n")
                      .arg(v.id, o.id, outcomeText(v.outcome), v.claim, v.criterion, v.evidence);
    }

    md += "\n## Metrics\n";
    for (int si = 0; si < 2; ++si) {
        for (int pi = 0; pi < 2; ++pi) {
            const auto plant = core::makePlant(kPlants[pi].id);
            const QString u =
                QString::fromUtf8(plant->inputUnit().data(), static_cast<qsizetype>(plant->inputUnit().size()));
            const Run& a = findRun(si, pi, 0);
            const Run& b = findRun(si, pi, 1);
            const core::Metrics* ms[] = {&a.mHrsmc, &a.mHrfsmc, &b.mHrfsmc};
            md += QString("\n### %1, %2\n\n").arg(kPlants[pi].title, kSettings[si].title);
            md += "| Metric | HRSMC | HRFSMC k1 = 0.01 | HRFSMC k1 = 5 |\n|---|---|---|---|\n";
            for (int j = 0; j < plant->states(); j += 2) {
                md += "| settling time of " + QString::fromStdString(plant->stateName(j)) + " [s] |";
                for (const auto* m : ms) md += " " + cell(m->settlingTime[j], 3) + " |";
                md += "\n";
            }
            auto row = [&](const QString& name, auto get, int decimals) {
                md += "| " + name + " |";
                for (const auto* m : ms) md += " " + cell(get(*m), decimals) + " |";
                md += "\n";
            };
            row(
                "whole-plant settling time [s]", [](const core::Metrics& m) { return m.settlingTimeAll(); }, 3);
            row(
                "peak \\|u\\| [" + u + "]", [](const core::Metrics& m) { return m.peakAbsU; }, 3);
            row(
                "chattering index Σ\\|Δu\\|/T [" + u + "/s]", [](const core::Metrics& m) { return m.chatteringIndex; },
                2);
            row(
                "RMS of u over the last second [" + u + "]", [](const core::Metrics& m) { return m.rmsULastSecond; },
                4);
            row(
                "sign changes of u over the last second",
                [](const core::Metrics& m) { return double(m.signChangesLastSecond); }, 0);
        }
    }

    md +=
        "\n## Figures\n\nEach figure: (a) the whole run, (b) the paper's zoom window. HRSMC blue, HRFSMC "
        "k1 = 0.01 orange, HRFSMC k1 = 5 green. Pendubot angles are controller coordinates (x1 = q1 − π/2, "
        "x3 = q2); for the cart double pendulum θ1 = x3 and θ2 = x1 + x3.\n";
    for (int si = 0; si < 2; ++si) {
        md += "\n### " + QString::fromLatin1(kSettings[si].title) + "\n\n";
        for (const auto& f : figureMarkdown[si]) md += f + "\n\n";
    }
    md += "## Files\n\n";
    for (const auto& f : result.files) md += "- `" + f + "`\n";
    md += "- `report.md`, `report.html`\n";

    if (!write("report.md", md.toUtf8())) return result;
    QTextDocument doc;
    doc.setMarkdown(md);
    QString html = doc.toHtml();
    if (!write("report.html", html.toUtf8())) return result;
    step("wrote the report");
    return result;
}

}  // namespace hsmc::report
