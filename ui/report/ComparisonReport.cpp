// SPDX-License-Identifier: MIT
#include "ComparisonReport.h"

#include "QtText.h"

#include "Palette.h"
#include "ReportDocument.h"
#include "control/ControllerKind.h"
#include "sim/RunStatusWord.h"

#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hsmc::report {

namespace {

using io::qs;

// The decimals `hsmc-cli run` prints each metric with (app/cli/CliCommands.cpp, printMetrics).
constexpr int kSettlingDecimals = 3;
constexpr int kIaeDecimals = 5;
constexpr int kPeakDecimals = 4;
constexpr int kU2Decimals = 6;
constexpr int kChatteringDecimals = 2;

QString fixed(double v, int decimals)
{
    return std::isnan(v) ? QStringLiteral("—") : QString::number(v, 'f', decimals);
}

QString full(double v)
{
    return std::isnan(v) ? QString() : QString::number(v, 'g', 12);
}

// "N·m" squared is "(N·m)²", "N" squared "N²".
QString squared(const QString& unit)
{
    return (unit.contains(QChar(0x00B7)) ? '(' + unit + ')' : unit) + QStringLiteral("²");
}

QString displayName(const std::string& id)
{
    const auto* kind = core::findControllerKind(id);
    return kind ? qs(kind->displayName) : QString::fromStdString(id);
}

// The "fell?" cell: "no" for a run that reached the duration, else how and when it stopped.
QString outcome(const core::RunResult& r)
{
    const QString at = QString(" at t = %1 s").arg(r.tEnd, 0, 'f', 3);
    switch (r.status) {
        case core::RunStatus::Running:
            return QStringLiteral("no");
        case core::RunStatus::Fell:
            return "fell" + at;
        case core::RunStatus::Diverged:
            return "diverged" + at;
        case core::RunStatus::Singular:
            return "law singular" + at;
        case core::RunStatus::Refused:
            return QStringLiteral("refused");
        case core::RunStatus::Cancelled:
            return QStringLiteral("cancelled");
    }
    return {};
}

std::vector<int> positions(const core::Plant& plant)
{
    std::vector<int> js;
    for (int j = 0; j < plant.states(); j += 2) js.push_back(j);
    return js;
}

}  // namespace

ComparisonReport::ComparisonReport(const core::Scenario& s, std::vector<core::ComparisonRun> runs, QString command)
    : scenario_(s),
      plant_(core::makePlant(s.plant, s.plantParams)),
      runs_(std::move(runs)),
      command_(std::move(command))
{
}

QStringList ComparisonReport::header() const
{
    const QString u = qs(plant_->inputUnit());
    QStringList h{"controller", "settling time [s]"};
    for (int j : positions(*plant_))
        h << QString("IAE x%1 [%2·s]").arg(j + 1).arg(QString::fromStdString(plant_->stateUnit(j)));
    h << "peak |u| [" + u + "]"
      << "∫u² dt [" + squared(u) + "·s]"
      << "chattering [" + u + "/s]"
      << "fell?";
    return h;
}

std::vector<QStringList> ComparisonReport::rows() const
{
    std::vector<QStringList> out;
    for (const auto& run : runs_) {
        QStringList row{displayName(run.controller)};
        const bool measured = !run.result.lanes.empty();
        const core::Metrics m = measured ? run.result.lanes.front() : core::Metrics{};
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double settling = measured ? m.settlingTimeAll() : nan;
        row << (measured && std::isnan(settling) ? QStringLiteral("not settled") : fixed(settling, kSettlingDecimals));
        for (int j : positions(*plant_)) row << fixed(measured ? m.iae[j] : nan, kIaeDecimals);
        row << fixed(measured ? m.peakAbsU : nan, kPeakDecimals) << fixed(measured ? m.integralU2 : nan, kU2Decimals)
            << fixed(measured ? m.chatteringIndex : nan, kChatteringDecimals) << outcome(run.result);
        out.push_back(row);
    }
    return out;
}

int ComparisonReport::stopped() const
{
    return static_cast<int>(
        std::count_if(runs_.begin(), runs_.end(), [](const auto& r) { return !r.result.finished(); }));
}

QString ComparisonReport::scenarioText() const
{
    QStringList x0;
    for (int j = 0; j < plant_->states(); ++j) x0 << QString::number(scenario_.x0[j], 'g', 6);
    const auto& sim = scenario_.sim;
    QString text = QString("%1, %2 s from x0 = (%3), Ts = %4 s, ")
                       .arg(qs(plant_->displayName()))
                       .arg(scenario_.duration, 0, 'g', 6)
                       .arg(x0.join(", "))
                       .arg(sim.ts, 0, 'g', 6);
    text += sim.integrator == core::Integrator::Rk4 ? QString("%1 RK4 substeps, ").arg(sim.substeps)
                                                    : QStringLiteral("controlled stepper, ");
    text += sim.disturbance ? QString("disturbance d_i = %1·(2r − 1) with seed %2.").arg(sim.amplitude).arg(sim.seed)
                            : QStringLiteral("no disturbance.");
    return text +
           " Each controller runs on its own copy of the plant, from the same x0 and with the same disturbance"
           " sequence, with its gains from the scenario.";
}

QString ComparisonReport::markdown(const std::vector<ComparisonFigure>& figures) const
{
    ReportDocument doc("Controllers compared: " + qs(plant_->displayName()));
    doc.paragraph(scenarioText());
    doc.table(header(), rows());
    doc.paragraph(
        "Settling time: the last time any position (x1, x3, …) was outside 2 % of its peak; \"not settled\" when "
        "one still was at the end or the run stopped. IAE: ∫|x_j| dt. Chattering: the total variation of u per "
        "second. A run that stopped is measured up to its stop.");
    std::vector<ReportText> why;
    for (const auto& run : runs_)
        if (!run.result.finished() && !run.result.message.empty())
            why.push_back(
                {strong(displayName(run.controller)), plain(": " + QString::fromStdString(run.result.message))});
    if (!why.empty()) doc.bulletList(why);
    doc.paragraph(QStringLiteral("Made by (rerun it to refresh this page):"));
    doc.codeBlock(command_);
    for (const auto& f : figures) doc.figure(f.baseName + ".png", f.spec.title);
    return doc.toMarkdown();
}

QByteArray ComparisonReport::csv() const
{
    QString text;
    QTextStream out(&text);
    QStringList h{"controller", "status", "t_end [s]", "settling time [s]"};
    const auto js = positions(*plant_);
    const QStringList shown = header();
    for (std::size_t i = 0; i < js.size(); ++i) h << shown[static_cast<qsizetype>(2 + i)];
    h << shown.mid(static_cast<qsizetype>(2 + js.size()), 3) << "message";
    auto cell = [](QString v) {
        if (v.contains(',') || v.contains('"')) v = '"' + v.replace("\"", "\"\"") + '"';
        return v;
    };
    QStringList line;
    for (const auto& c : h) line << cell(c);
    out << line.join(',') << '\n';
    for (const auto& run : runs_) {
        const bool measured = !run.result.lanes.empty();
        const core::Metrics m = measured ? run.result.lanes.front() : core::Metrics{};
        const double nan = std::numeric_limits<double>::quiet_NaN();
        line = QStringList{QString::fromStdString(run.controller), qs(core::statusWord(run.result.status)),
                           full(run.result.tEnd), full(measured ? m.settlingTimeAll() : nan)};
        for (int j : js) line << full(measured ? m.iae[j] : nan);
        line << full(measured ? m.peakAbsU : nan) << full(measured ? m.integralU2 : nan)
             << full(measured ? m.chatteringIndex : nan) << QString::fromStdString(run.result.message);
        for (auto& c : line) c = cell(c);
        out << line.join(',') << '\n';
    }
    out.flush();
    return text.toUtf8();
}

std::vector<ComparisonFigure> ComparisonReport::figures() const
{
    // Panel (b) zooms onto the end of the run: the steady state, a second of it for a position
    // (what is left of the oscillation), 50 ms for u (each switch of the law visible).
    const double to = scenario_.duration;
    auto figure = [&](const QString& base, const QString& what, const QString& yTitle, double zoom, auto value) {
        ComparisonFigure f{base, {}};
        f.spec.title = qs(plant_->displayName()) + ": " + what + " under each controller";
        f.spec.yTitle = yTitle;
        f.spec.zoomFrom = std::max(0.0, to - zoom);
        f.spec.zoomTo = to;
        for (const auto& run : runs_) {
            FigureSeries s;
            const auto* kind = core::findControllerKind(run.controller);
            s.label = displayName(run.controller);
            s.color = kind ? ui::palette::laneColour(*kind) : QColor(Qt::black);
            s.t.reserve(static_cast<qsizetype>(run.t.size()));
            s.y.reserve(static_cast<qsizetype>(run.t.size()));
            for (std::size_t k = 0; k < run.t.size(); ++k) {
                s.t.push_back(run.t[k]);
                s.y.push_back(value(run, k));
            }
            f.spec.series.push_back(std::move(s));
        }
        return f;
    };
    std::vector<ComparisonFigure> out;
    for (int j : positions(*plant_)) {
        const QString name = QString::fromStdString(plant_->stateName(j));
        out.push_back(figure(QString("comparison_x%1").arg(j + 1), name,
                             name + " [" + QString::fromStdString(plant_->stateUnit(j)) + "]", 1.0,
                             [j](const core::ComparisonRun& r, std::size_t k) { return r.x[k][j]; }));
    }
    out.push_back(figure("comparison_u", "the input u", "u [" + qs(plant_->inputUnit()) + "]", 0.05,
                         [](const core::ComparisonRun& r, std::size_t k) { return r.u[k]; }));
    return out;
}

}  // namespace hsmc::report
