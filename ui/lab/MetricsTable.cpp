// SPDX-License-Identifier: MIT
#include "MetricsTable.h"

#include "widgets/LaneLabels.h"
#include "widgets/Palette.h"

#include "sim/Scenario.h"

#include <QHeaderView>

#include <cmath>

namespace hsmc::ui {

namespace {
enum RowId { Settling, PeakU, Chattering, RmsU, FirstIae };
}

MetricsTable::MetricsTable(QWidget* parent) : QTableWidget(parent)
{
    setObjectName(QStringLiteral("metricsTable"));
    setColumnCount(2);
    const core::Scenario defaults;  // core's default pair until setLanes
    setLanes(laneKind(defaults, 0), laneKind(defaults, 1));
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setSelectionMode(QAbstractItemView::NoSelection);
    setFocusPolicy(Qt::NoFocus);
    setAlternatingRowColors(true);
}

void MetricsTable::setPlant(std::shared_ptr<const core::Plant> plant, double ts)
{
    plant_ = std::move(plant);
    const int n = plant_ ? plant_->subsystems() : 0;
    for (auto& a : acc_) a.emplace(2 * n, ts);
    setRowCount(FirstIae + n);
    QStringList labels{tr("Settling time (2 %)"), tr("Peak |u|"), tr("Chattering index"), tr("RMS u, last 1 s")};
    const QString unit =
        plant_ ? QString::fromUtf8(plant_->inputUnit().data(), static_cast<qsizetype>(plant_->inputUnit().size()))
               : QString();
    for (int i = 0; i < n; ++i)
        labels << tr("IAE x%1 (%2·s)").arg(2 * i + 1).arg(QString::fromStdString(plant_->stateUnit(2 * i)));
    setVerticalHeaderLabels(labels);
    const QStringList tips{tr("When every position last left 2 % of its peak (s)"),
                           tr("Largest |u| so far (%1)").arg(unit),
                           tr("Total variation of u per second, Σ|Δu|/T (%1/s): the chattering").arg(unit),
                           tr("Root mean square of u over the last second (%1)").arg(unit)};
    for (int r = 0; r < rowCount(); ++r) {
        for (int c = 0; c < 2; ++c) {
            auto* item = new QTableWidgetItem(QStringLiteral("—"));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            setItem(r, c, item);
        }
        if (r < tips.size())
            verticalHeaderItem(r)->setToolTip(tips[r]);
        else
            verticalHeaderItem(r)->setToolTip(tr("Integral of the absolute error ∫|x| dt"));
    }
    dirty_ = true;
    refresh();
}

void MetricsTable::setLanes(const core::ControllerKind& left, const core::ControllerKind& right)
{
    setHorizontalHeaderLabels({laneName(left), laneName(right)});
    horizontalHeaderItem(0)->setForeground(palette::laneColour(left));
    horizontalHeaderItem(1)->setForeground(palette::laneColour(right));
}

void MetricsTable::clear()
{
    for (auto& a : acc_)
        if (a) a->reset();
    dirty_ = true;
    refresh();
}

void MetricsTable::add(int lane, const core::Sample& s)
{
    if (!acc_[lane]) return;
    acc_[lane]->add(s);
    dirty_ = true;
}

core::Metrics MetricsTable::metrics(int lane) const
{
    return acc_[lane] ? acc_[lane]->result() : core::Metrics{};
}
std::uint64_t MetricsTable::count(int lane) const
{
    return acc_[lane] ? acc_[lane]->count() : 0;
}

void MetricsTable::refresh()
{
    if (!dirty_ || !plant_) return;
    dirty_ = false;
    const int n = plant_->subsystems();
    core::Metrics m[2];
    bool has[2];
    for (int lane = 0; lane < 2; ++lane) {
        has[lane] = acc_[lane] && acc_[lane]->count() > 1;
        if (has[lane]) m[lane] = acc_[lane]->result();
    }
    auto put = [&](int row, double a, double b, int prec, bool lowerIsBetter) {
        const double v[2] = {a, b};
        for (int c = 0; c < 2; ++c) {
            QTableWidgetItem* it = item(row, c);
            it->setText(has[c] && std::isfinite(v[c]) ? QString::number(v[c], 'f', prec) : QStringLiteral("—"));
            QFont f = font();
            const bool better = has[0] && has[1] && std::isfinite(v[0]) && std::isfinite(v[1]) &&
                                (lowerIsBetter ? v[c] < v[1 - c] : v[c] > v[1 - c]);
            f.setBold(better);
            it->setFont(f);
        }
    };
    put(Settling, m[0].settlingTimeAll(), m[1].settlingTimeAll(), 3, true);
    put(PeakU, m[0].peakAbsU, m[1].peakAbsU, 3, true);
    put(Chattering, m[0].chatteringIndex, m[1].chatteringIndex, 1, true);
    put(RmsU, m[0].rmsULastSecond, m[1].rmsULastSecond, 4, true);
    for (int i = 0; i < n; ++i) put(FirstIae + i, m[0].iae[2 * i], m[1].iae[2 * i], 4, true);
}

}  // namespace hsmc::ui
