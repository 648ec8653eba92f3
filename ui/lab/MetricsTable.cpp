// SPDX-License-Identifier: MIT
#include "MetricsTable.h"

#include "EditLanes.h"

#include "widgets/LaneLabels.h"
#include "widgets/Palette.h"

#include <QHeaderView>
#include <QStringList>

#include <cmath>
#include <limits>

namespace hsmc::ui {

namespace {
enum RowId { Settling, PeakU, Chattering, RmsU, FirstIae };
constexpr std::size_t kKept = 16384;  // samples kept per lane to measure a span again from its edit
}  // namespace

MetricsTable::MetricsTable(QWidget* parent) : QTableWidget(parent)
{
    setObjectName(QStringLiteral("metricsTable"));
    setColumnCount(2);
    const core::Scenario defaults;  // core's default pair until setLanes
    scenario_ = defaults;
    setLanes(laneKind(defaults, 0), laneKind(defaults, 1));
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setSelectionMode(QAbstractItemView::NoSelection);
    setFocusPolicy(Qt::NoFocus);
    setAlternatingRowColors(true);
    setWordWrap(true);
    setItemDelegate(referenceDelegate(this));  // a reference run's value under each live one
}

void MetricsTable::setPlant(std::shared_ptr<const core::Plant> plant, double ts)
{
    plant_ = std::move(plant);
    const int n = plant_ ? plant_->subsystems() : 0;
    for (auto& a : acc_) a.emplace(2 * n, ts);
    for (auto& a : whole_) a.emplace(2 * n, ts);
    for (int lane = 0; lane < 2; ++lane) {
        kept_[lane].clear();
        keptHead_[lane] = 0;
        spanStart_[lane] = 0.0;
        spanWhat_[lane].clear();
    }
    setRowCount(FirstIae + n);
    QStringList labels{tr("Settling time (2 %)"), tr("Peak |u|"), tr("Chattering index"), tr("RMS u")};
    const QString unit =
        plant_ ? QString::fromUtf8(plant_->inputUnit().data(), static_cast<qsizetype>(plant_->inputUnit().size()))
               : QString();
    QStringList positions;
    for (int i = 0; i < n; ++i) {
        labels << tr("IAE x%1 (%2·s)").arg(2 * i + 1).arg(QString::fromStdString(plant_->stateUnit(2 * i)));
        positions << QStringLiteral("x%1").arg(2 * i + 1);
    }
    setVerticalHeaderLabels(labels);
    const QString span =
        tr("Measured over the span in the column's header: since the last edit that changed "
           "that controller's parameters, or since the last reset.");
    const QStringList tips{
        tr("Settling time (s): from the start of the span until every position (%1) last left its 2 % band — "
           "2 % of its largest |x| since the last reset. \"not settled\" while a position is still outside its "
           "band at the latest sample.\n%2")
            .arg(positions.join(QStringLiteral(", ")), span),
        tr("Peak |u| (%1): the largest magnitude of the control effort u over the span.\n%2").arg(unit, span),
        tr("Chattering index (%1/s): the total variation of u per second over the span, Σ|Δu| / T.\n%2")
            .arg(unit, span),
        tr("RMS u (%1): the root mean square of the control effort over the span, √(∫u² dt / T).\n%2").arg(unit, span)};
    for (int r = 0; r < rowCount(); ++r) {
        for (int c = 0; c < 2; ++c) {
            auto* item = new QTableWidgetItem(QStringLiteral("—"));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            setItem(r, c, item);
        }
        if (r < tips.size())
            verticalHeaderItem(r)->setToolTip(tips[r]);
        else
            verticalHeaderItem(r)->setToolTip(
                tr("IAE of x%1 (%2·s): the integral of its absolute error, ∫|x%1| dt, over the span.\n%3")
                    .arg(2 * (r - FirstIae) + 1)
                    .arg(QString::fromStdString(plant_->stateUnit(2 * (r - FirstIae))), span));
    }
    updateHeaders();
    dirty_ = true;
    refresh();
}

void MetricsTable::setLanes(const core::ControllerKind& left, const core::ControllerKind& right)
{
    kinds_[0] = &left;
    kinds_[1] = &right;
    updateHeaders();
}

void MetricsTable::setScenario(const core::Scenario& s)
{
    scenario_ = s;
}

QString MetricsTable::spanText(int lane) const
{
    if (spanWhat_[lane].isEmpty()) return tr("since reset");
    return tr("since t = %1 s (last edit: %2)").arg(spanStart_[lane], 0, 'f', 1).arg(spanWhat_[lane]);
}

void MetricsTable::updateHeaders()
{
    for (int c = 0; c < 2; ++c) {
        if (!kinds_[c]) continue;
        QTableWidgetItem* h = horizontalHeaderItem(c);
        if (!h) {
            h = new QTableWidgetItem;
            setHorizontalHeaderItem(c, h);
        }
        // On three lines in a narrow dock: "HRSMC / since t = 12.3 s / last edit: k".
        const QString span = spanWhat_[c].isEmpty()
                                 ? spanText(c)
                                 : tr("since t = %1 s\nlast edit: %2").arg(spanStart_[c], 0, 'f', 1).arg(spanWhat_[c]);
        const bool ref = reference_[c].has_value();
        h->setText(QStringLiteral("%1\n%2").arg(laneName(*kinds_[c]), span) +
                   (ref ? tr("\nref: whole run") : QString()));
        h->setForeground(palette::laneColour(*kinds_[c]));
        h->setToolTip(tr("%1: every measure below is %2.").arg(laneName(*kinds_[c]), spanText(c)) +
                      (ref ? tr("\nUnder each, in grey: the reference run's measure (the run drawn pale under the "
                                "live curves) over that whole run, from its start to t = %1 s, not since an edit.")
                                 .arg(referenceEnd_[c], 0, 'f', 2)
                           : QString()));
    }
}

void MetricsTable::clear()
{
    for (int lane = 0; lane < 2; ++lane) {
        if (acc_[lane]) acc_[lane]->reset();
        if (whole_[lane]) whole_[lane]->reset();
        kept_[lane].clear();
        keptHead_[lane] = 0;
        spanStart_[lane] = 0.0;
        spanWhat_[lane].clear();
    }
    updateHeaders();
    dirty_ = true;
    refresh();
}

void MetricsTable::add(int lane, const core::Sample& s)
{
    if (!acc_[lane]) return;
    if (whole_[lane]) whole_[lane]->add(s);
    lastT_[lane] = s.t;
    std::vector<Kept>& kept = kept_[lane];
    const Kept k{s.t, s.x, s.control.u};
    if (kept.size() < kKept) {
        kept.push_back(k);
    } else {
        kept[keptHead_[lane]] = k;
        keptHead_[lane] = (keptHead_[lane] + 1) % kKept;
    }
    // A sample from before the span's edit, drained after the edit was reported: not the span's.
    if (s.t < spanStart_[lane] - 1e-9) return;
    acc_[lane]->add(s);
    dirty_ = true;
}

void MetricsTable::edited(double t, const core::Event& e)
{
    const std::uint32_t lanes = scenario_.lanes.size() >= 2 ? changedLanes(e, scenario_) : 3u;
    for (int lane = 0; lane < 2; ++lane) {
        if (!(lanes & (1u << lane))) continue;
        QStringList names;
        if (e.kind == core::EventKind::Kick) names << tr("kick");
        const std::string controller =
            static_cast<std::size_t>(lane) < scenario_.lanes.size() ? scenario_.lanes[lane].controller : std::string();
        for (const core::Assignment& a : e.changes)
            if (e.lanes == 0 || core::controllerReads(controller, a.name))
                names << parameterSymbol(QString::fromStdString(a.name));
        // Two names, or the first and how many more: the header's column is narrow at 1366 px.
        const QString what = names.size() <= 2 ? names.join(QStringLiteral(", "))
                                               : QStringLiteral("%1 +%2").arg(names.first()).arg(names.size() - 1);
        restart(lane, t, what.isEmpty() ? tr("settings") : what);
    }
}

void MetricsTable::restart(int lane, double t, const QString& what)
{
    if (!acc_[lane]) return;
    acc_[lane]->restartSpan();
    spanStart_[lane] = t;
    spanWhat_[lane] = what;
    // The samples of the span already drained (the edit is reported after them): measured again.
    const std::vector<Kept>& kept = kept_[lane];
    const std::size_t n = kept.size();
    const std::size_t first = n < kKept ? 0 : keptHead_[lane];
    core::Sample s;
    for (std::size_t i = 0; i < n; ++i) {
        const Kept& k = kept[(first + i) % n];
        if (k.t < t - 1e-9) continue;
        s.t = k.t;
        s.x = k.x;
        s.control.u = k.u;
        acc_[lane]->add(s);
    }
    updateHeaders();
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
    auto put = [&](int row, double a, double b, int prec, bool lowerIsBetter, const QString& notFinite) {
        const double v[2] = {a, b};
        for (int c = 0; c < 2; ++c) {
            QTableWidgetItem* it = item(row, c);
            it->setText(!has[c]               ? QStringLiteral("—")
                        : std::isfinite(v[c]) ? QString::number(v[c], 'f', prec)
                                              : notFinite);
            QFont f = font();
            const bool better = has[0] && has[1] && std::isfinite(v[0]) && std::isfinite(v[1]) &&
                                (lowerIsBetter ? v[c] < v[1 - c] : v[c] > v[1 - c]);
            f.setBold(better);
            it->setFont(f);
        }
    };
    auto rms = [](const core::Metrics& x) {
        return x.duration > 0.0 ? std::sqrt(x.integralU2 / x.duration) : std::numeric_limits<double>::quiet_NaN();
    };
    const QString dash = QStringLiteral("—");
    put(Settling, m[0].settlingTimeAll(), m[1].settlingTimeAll(), 3, true, tr("not settled"));
    put(PeakU, m[0].peakAbsU, m[1].peakAbsU, 3, true, dash);
    put(Chattering, m[0].chatteringIndex, m[1].chatteringIndex, 1, true, dash);
    put(RmsU, rms(m[0]), rms(m[1]), 4, true, dash);
    for (int i = 0; i < n; ++i) put(FirstIae + i, m[0].iae[2 * i], m[1].iae[2 * i], 4, true, dash);
    showReference();
}

}  // namespace hsmc::ui
