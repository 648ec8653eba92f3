// SPDX-License-Identifier: MIT
#include "PaperFigures.h"

#include "Palette.h"
#include "control/ControllerKind.h"
#include "plants/Plant.h"

#include <algorithm>

namespace hsmc::report {

namespace {

using Q = FigureQuantity;
using S = FigureSeriesSet;
constexpr PaperFigure kFigures[] = {
    {7, 0, Q::Link1, S::HrsmcAndSmallK1},   {8, 0, Q::Link2, S::HrsmcAndSmallK1},
    {9, 0, Q::Input, S::HrsmcOnly},         {10, 0, Q::Input, S::SmallK1Only},
    {11, 0, Q::Link1, S::HrsmcAndLargeK1},  {12, 0, Q::Link2, S::HrsmcAndLargeK1},
    {13, 0, Q::Input, S::HrsmcAndLargeK1},  {15, 1, Q::Theta1, S::HrsmcAndSmallK1},
    {16, 1, Q::Theta2, S::HrsmcAndSmallK1}, {17, 1, Q::Cart, S::HrsmcAndSmallK1},
    {18, 1, Q::Input, S::HrsmcOnly},        {19, 1, Q::Input, S::SmallK1Only},
    {20, 1, Q::Theta1, S::HrsmcAndLargeK1}, {21, 1, Q::Theta2, S::HrsmcAndLargeK1},
    {22, 1, Q::Cart, S::HrsmcAndLargeK1},   {23, 1, Q::Input, S::HrsmcAndLargeK1},
};

double value(const core::Sample& s, FigureQuantity q)
{
    switch (q) {
        case Q::Link1:
            return s.x[0];  // x1 = q1 − π/2
        case Q::Link2:
            return s.x[2];  // x3 = q2
        case Q::Theta1:
            return s.x[2];  // x3 = θ1
        case Q::Theta2:
            return s.x[0] + s.x[2];  // θ2 = x1 + x3
        case Q::Cart:
            return s.x[4];  // x5
        case Q::Input:
            return s.control.u;
    }
    return 0.0;
}

const char* quantityKey(FigureQuantity q)
{
    switch (q) {
        case Q::Link1:
            return "link1";
        case Q::Link2:
            return "link2";
        case Q::Theta1:
            return "theta1";
        case Q::Theta2:
            return "theta2";
        case Q::Cart:
            return "cart";
        case Q::Input:
            return "u";
    }
    return "";
}

QString quantityAxisTitle(FigureQuantity q, const QString& inputUnit)
{
    switch (q) {
        case Q::Link1:
            return QStringLiteral("link 1 angle q1 − π/2 [rad]");
        case Q::Link2:
            return QStringLiteral("link 2 angle q2 [rad]");
        case Q::Theta1:
            return QStringLiteral("pendulum 1 angle θ1 [rad]");
        case Q::Theta2:
            return QStringLiteral("pendulum 2 angle θ2 [rad]");
        case Q::Cart:
            return QStringLiteral("cart position x [m]");
        case Q::Input:
            return QString("control u [%1]").arg(inputUnit);
    }
    return {};
}

QString quantityCaption(FigureQuantity q, std::size_t plant)
{
    switch (q) {
        case Q::Link1:
            return QStringLiteral("angle of link 1");
        case Q::Link2:
            return QStringLiteral("angle of link 2");
        case Q::Theta1:
            return QStringLiteral("angle of pendulum 1");
        case Q::Theta2:
            return QStringLiteral("angle of pendulum 2");
        case Q::Cart:
            return QStringLiteral("cart position");
        case Q::Input:
            return QString::fromLatin1(ReproductionPlan::plants()[plant].inputCaption);
    }
    return {};
}

QString name(std::string_view controllerId)
{
    const auto n = core::controllerKind(controllerId).displayName;
    return QString::fromUtf8(n.data(), static_cast<qsizetype>(n.size()));
}

QString hrfsmcLabel(std::size_t k1)
{
    return QString("%1, k1 = %2").arg(name("hrfsmc"), ReproductionPlan::k1Text(k1));
}

QString seriesKey(FigureSeriesSet s)
{
    switch (s) {
        case S::HrsmcAndSmallK1:
            return "k1-" + ReproductionPlan::k1Text(0);
        case S::HrsmcOnly:
            return QStringLiteral("hrsmc");
        case S::SmallK1Only:
            return "hrfsmc-k1-" + ReproductionPlan::k1Text(0);
        case S::HrsmcAndLargeK1:
            return "k1-" + ReproductionPlan::k1Text(1);
    }
    return {};
}

QString seriesCaption(FigureSeriesSet s)
{
    switch (s) {
        case S::HrsmcAndSmallK1:
            return QString("%1 vs %2").arg(name("hrsmc"), hrfsmcLabel(0));
        case S::HrsmcOnly:
            return name("hrsmc");
        case S::SmallK1Only:
            return hrfsmcLabel(0);
        case S::HrsmcAndLargeK1:
            return QString("%1 vs %2").arg(name("hrsmc"), hrfsmcLabel(1));
    }
    return {};
}

// One controller's curve from a run; an empty curve when the run has no such lane.
FigureSeries curve(const CaseRun& run, std::string_view controllerId, FigureQuantity q, const QString& label,
                   const QColor& colour)
{
    FigureSeries s;
    s.label = label;
    s.color = colour;
    const auto lane = core::findLane(run.scenario, controllerId);
    if (!lane || *lane >= run.lanes.size()) return s;
    const auto& rows = run.lanes[*lane];
    s.t.reserve(static_cast<qsizetype>(rows.size()));
    s.y.reserve(static_cast<qsizetype>(rows.size()));
    for (const auto& r : rows) {
        s.t.push_back(r.t);
        s.y.push_back(value(r, q));
    }
    return s;
}

}  // namespace

std::span<const PaperFigure> PaperFigures::all()
{
    return kFigures;
}

QString PaperFigures::baseName(const PaperFigure& f)
{
    return QString("fig%1_%2_%3_%4")
        .arg(f.number, 2, 10, QChar('0'))
        .arg(QLatin1String(ReproductionPlan::plants()[f.plant].id), QLatin1String(quantityKey(f.quantity)),
             seriesKey(f.series));
}

QString PaperFigures::title(const PaperFigure& f, const ReproductionSetting& setting)
{
    return QString("Fig. %1 — %2, %3: %4 (%5)")
        .arg(f.number)
        .arg(ReproductionPlan::plantTitle(f.plant), quantityCaption(f.quantity, f.plant), seriesCaption(f.series),
             setting.id);
}

FigureSpec PaperFigures::spec(const PaperFigure& f, const ReproductionSetting& setting, const CaseRun& smallK1,
                              const CaseRun& largeK1, double durationScale)
{
    const ReproductionPlant& p = ReproductionPlan::plants()[f.plant];
    const auto unit = core::makePlant(p.id)->inputUnit();
    FigureSpec spec;
    spec.title = title(f, setting);
    spec.yTitle = quantityAxisTitle(f.quantity, QString::fromUtf8(unit.data(), static_cast<qsizetype>(unit.size())));
    const double zoomScale = std::min(1.0, durationScale);
    spec.zoomFrom = p.zoomFrom * zoomScale;
    spec.zoomTo = p.zoomTo * zoomScale;
    const QColor hrsmc = ui::palette::laneColour(core::controllerKind("hrsmc"));
    const QColor hrfsmc = ui::palette::laneColour(core::controllerKind("hrfsmc"));
    // HRSMC's run is the same in both cases of a plant (its parameters do not include k1): the
    // k1 = 0.01 case's lane is drawn.
    if (f.series != S::SmallK1Only) spec.series.push_back(curve(smallK1, "hrsmc", f.quantity, name("hrsmc"), hrsmc));
    if (f.series == S::HrsmcAndSmallK1 || f.series == S::SmallK1Only)
        spec.series.push_back(curve(smallK1, "hrfsmc", f.quantity, hrfsmcLabel(0), hrfsmc));
    if (f.series == S::HrsmcAndLargeK1)
        spec.series.push_back(curve(largeK1, "hrfsmc", f.quantity, hrfsmcLabel(1), QColor(QRgb{kHrfsmcLargeK1Rgb})));
    return spec;
}

}  // namespace hsmc::report
