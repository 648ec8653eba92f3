// SPDX-License-Identifier: MIT
#include "PlotRows.h"

#include "io/TextFormat.h"

#include <QCoreApplication>
#include <QStringList>

namespace hsmc::ui {

namespace {
QString qs(const std::string& s)
{
    return QString::fromStdString(s);
}
QString tr(const char* text)
{
    return QCoreApplication::translate("PlotRows", text);
}
}  // namespace

QString signalSymbol(const core::SignalInfo& signal)
{
    switch (signal.kind) {
        case core::SignalKind::StateEntry:
            return QStringLiteral("x") + io::subscript(signal.index + 1);
        case core::SignalKind::Input:
            return QStringLiteral("u");
        case core::SignalKind::Surface:
            return QStringLiteral("s") + io::subscript(signal.index + 1);
        case core::SignalKind::TopSurface:
            return QStringLiteral("Sₙ");
        case core::SignalKind::Layer:
            return QStringLiteral("S") + io::subscript(signal.index + 1);
        case core::SignalKind::Eta:
            return QStringLiteral("η");
        case core::SignalKind::Disturbance:
            return QStringLiteral("d") + io::subscript(signal.index + 1);
        case core::SignalKind::SeenState:
            return QStringLiteral("y") + io::subscript(signal.index + 1);
        case core::SignalKind::UEquivalent:
        case core::SignalKind::UReaching:
        case core::SignalKind::USwitching:
        case core::SignalKind::UMismatch:
        case core::SignalKind::AppliedInput:
        case core::SignalKind::EffectiveMismatch:
        case core::SignalKind::LumpedBound:
            break;
    }
    return qs(signal.id);
}

std::vector<PlotRow> defaultPlotRows(const core::Plant& plant)
{
    const std::vector<core::SignalInfo> catalog = core::signalCatalog(plant);
    const auto info = [&](const std::string& id) -> const core::SignalInfo& {
        return catalog.at(static_cast<std::size_t>(core::findSignal(catalog, id)));
    };
    const int n = plant.subsystems();
    std::vector<PlotRow> rows;
    for (int i = 0; i < n; ++i) {
        const core::SignalInfo& x = info("x" + std::to_string(2 * i + 1));
        rows.push_back({{x.id}, QStringLiteral("%1 (%2)").arg(signalSymbol(x), qs(x.unit)), qs(x.label)});
    }
    const core::SignalInfo& u = info("u");
    const std::string_view what = plant.inputName();
    rows.push_back({{u.id},
                    QStringLiteral("u (%1)").arg(qs(u.unit)),
                    tr("u: %1").arg(QString::fromUtf8(what.data(), static_cast<qsizetype>(what.size())))});
    PlotRow surfaces;
    for (int i = 0; i < n; ++i) surfaces.signalIds.push_back("s" + std::to_string(i + 1));
    surfaces.signalIds.push_back("Sn");
    // S_n has a unit only when every subsystem's rate has the same one (the catalogue's rule).
    const std::string& unit = info("Sn").unit;
    surfaces.yTitle = QStringLiteral("s, Sₙ (%1)").arg(unit.empty() ? QStringLiteral("SI") : qs(unit));
    surfaces.caption = tr("sliding surfaces");
    rows.push_back(std::move(surfaces));
    return rows;
}

PlotRow plotRowFor(const std::vector<std::string>& ids, const core::Plant& plant,
                   const std::vector<core::SignalInfo>& catalog)
{
    for (PlotRow& d : defaultPlotRows(plant))
        if (d.signalIds == ids) return d;
    PlotRow row;
    QStringList symbols;
    std::string unit;
    bool shared = true;
    const core::SignalInfo* only = nullptr;
    for (const std::string& id : ids) {
        const int k = core::findSignal(catalog, id);
        if (k < 0) continue;
        const core::SignalInfo& s = catalog[static_cast<std::size_t>(k)];
        if (row.signalIds.empty())
            unit = s.unit;
        else
            shared = shared && s.unit == unit;
        row.signalIds.push_back(id);
        symbols << signalSymbol(s);
        only = &s;
    }
    const QString list = symbols.join(QStringLiteral(", "));
    row.yTitle = QStringLiteral("%1 (%2)").arg(list, shared && !unit.empty() ? qs(unit) : QStringLiteral("SI"));
    row.caption = row.signalIds.size() == 1 ? qs(only->label) : list;
    return row;
}

PlotRow mismatchRow(const core::Plant& plant)
{
    const std::vector<core::SignalInfo> catalog = core::plotSignals(plant, false);
    const std::string& unit = catalog.at(static_cast<std::size_t>(core::findSignal(catalog, "D"))).unit;
    return {{"d_eff", "D"},
            QStringLiteral("d_eff, D (%1)").arg(unit.empty() ? QStringLiteral("SI") : qs(unit)),
            tr("d_eff against its bound D")};  // short: the legend sits beside it
}

bool isPositionRow(const PlotRow& row, const std::vector<core::SignalInfo>& catalog)
{
    if (row.signalIds.empty()) return false;
    for (const std::string& id : row.signalIds) {
        const int k = core::findSignal(catalog, id);
        if (k < 0) return false;
        const core::SignalInfo& s = catalog[static_cast<std::size_t>(k)];
        if (s.kind != core::SignalKind::StateEntry || s.index % 2 != 0) return false;
    }
    return true;
}

}  // namespace hsmc::ui
