// SPDX-License-Identifier: MIT
#include "TuneForm.h"

#include "control/ControllerKind.h"
#include "control/ControllerParams.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <array>
#include <set>

namespace hsmc::ui {

namespace {
const std::array<core::TuneMetric, 6> kMetrics = {core::TuneMetric::SettlingTime, core::TuneMetric::Iae,
                                                  core::TuneMetric::IaeX1,        core::TuneMetric::PeakAbsU,
                                                  core::TuneMetric::IntegralU2,   core::TuneMetric::Chattering};
const std::array<core::TuneAlgorithm, 7> kAlgorithms = {
    core::TuneAlgorithm::Cmaes, core::TuneAlgorithm::Xnes, core::TuneAlgorithm::De,   core::TuneAlgorithm::Sade,
    core::TuneAlgorithm::Pso,   core::TuneAlgorithm::Sga,  core::TuneAlgorithm::Nsga2};

}  // namespace

QString TuneForm::metricLabel(core::TuneMetric m)
{
    switch (m) {
        case core::TuneMetric::SettlingTime:
            return tr("Settling time (s)");
        case core::TuneMetric::Iae:
            return tr("IAE of the positions");
        case core::TuneMetric::IaeX1:
            return tr("IAE of x₁ alone");
        case core::TuneMetric::PeakAbsU:
            return tr("Peak |u|");
        case core::TuneMetric::IntegralU2:
            return tr("Control energy ∫u² dt");
        case core::TuneMetric::Chattering:
            return tr("Chattering Σ|Δu|/T");
    }
    return {};
}

namespace {
QString num(double v)
{
    return QString::number(v, 'g', 6);
}

QTableWidgetItem* checkItem(const QString& text, const QString& data, bool checked)
{
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable);
    item->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
    item->setData(Qt::UserRole, data);
    return item;
}

QTableWidget* makeTable(const QStringList& headers)
{
    auto* t = new QTableWidget(0, static_cast<int>(headers.size()));
    t->setHorizontalHeaderLabels(headers);
    t->verticalHeader()->hide();
    t->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    for (int c = 1; c < headers.size(); ++c)
        t->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    t->setSelectionMode(QAbstractItemView::NoSelection);
    return t;
}

// A from/to cell: it remembers the default it was filled with, so an untouched cell means "the
// tuner's default range" exactly (the text shows it rounded to six digits).
QTableWidgetItem* rangeItem(const QString& text)
{
    auto* item = new QTableWidgetItem(text);
    item->setData(Qt::UserRole, text);
    return item;
}

bool untouched(const QTableWidgetItem* item)
{
    return item && item->text() == item->data(Qt::UserRole).toString();
}

std::optional<double> readNumber(const QTableWidgetItem* item)
{
    if (!item) return std::nullopt;
    bool ok = false;
    const QString text = item->text().trimmed();
    double v = text.toDouble(&ok);
    if (!ok) v = QLocale().toDouble(text, &ok);
    return ok ? std::optional<double>(v) : std::nullopt;
}
}  // namespace

TuneForm::TuneForm(QWidget* parent) : QWidget(parent)
{
    controller_ = new QComboBox;
    controller_->setObjectName(QStringLiteral("tuneController"));
    free_ = makeTable({tr("Free parameter"), tr("From"), tr("To")});
    free_->setObjectName(QStringLiteral("tuneFree"));
    free_->setToolTip(
        tr("The gains the tuner may move, each within its range (the default ranges keep "
           "every candidate a valid controller)"));
    cost_ = makeTable({tr("Cost term"), tr("Weight")});
    cost_->setObjectName(QStringLiteral("tuneCost"));
    cost_->setRowCount(static_cast<int>(kMetrics.size()));
    for (int r = 0; r < static_cast<int>(kMetrics.size()); ++r) {
        const QString id = QString::fromUtf8(core::metricId(kMetrics[r]).data());
        cost_->setItem(r, 0, checkItem(metricLabel(kMetrics[r]), id, false));
        cost_->setItem(r, 1, new QTableWidgetItem(QStringLiteral("1")));
    }
    cost_->setFixedHeight(cost_->verticalHeader()->length() + cost_->horizontalHeader()->sizeHint().height() + 4);
    connect(cost_, &QTableWidget::itemChanged, this, [this] { costTouched_ = true; });
    robust_ = new QSpinBox;
    robust_->setObjectName(QStringLiteral("tuneRobust"));
    robust_->setRange(0, 100000);
    robust_->setSpecialValueText(tr("nominal case only"));
    robust_->setToolTip(tr("Draws of the plant's parameters (±10 %) and of the disturbance each candidate is run on"));
    aggregate_ = new QComboBox;
    aggregate_->setObjectName(QStringLiteral("tuneAggregate"));
    aggregate_->addItem(tr("mean"), QStringLiteral("mean"));
    aggregate_->addItem(tr("worst case"), QStringLiteral("worst"));
    aggregate_->addItem(tr("90 % quantile"), QStringLiteral("q90"));
    algorithm_ = new QComboBox;
    algorithm_->setObjectName(QStringLiteral("tuneAlgorithm"));
    const QStringList names = {tr("CMA-ES"),
                               tr("xNES"),
                               tr("Differential evolution"),
                               tr("Self-adaptive DE"),
                               tr("Particle swarm"),
                               tr("Genetic algorithm"),
                               tr("NSGA-II (two objectives)")};
    for (std::size_t i = 0; i < kAlgorithms.size(); ++i)
        algorithm_->addItem(names[static_cast<int>(i)], QString::fromUtf8(core::toString(kAlgorithms[i]).data()));
    budget_ = new QSpinBox;
    budget_->setObjectName(QStringLiteral("tuneBudget"));
    budget_->setRange(1, 10000000);
    budget_->setValue(200);
    budget_->setSuffix(tr(" evaluations"));
    seed_ = new QSpinBox;
    seed_->setObjectName(QStringLiteral("tuneSeed"));
    seed_->setRange(0, 2147483647);
    seed_->setValue(1);
    duration_ = new QDoubleSpinBox;
    duration_->setObjectName(QStringLiteral("tuneDuration"));
    duration_->setRange(0.1, 600.0);
    duration_->setDecimals(2);
    duration_->setSuffix(tr(" s"));

    auto* form = new QFormLayout;
    form->addRow(tr("Controller"), controller_);
    form->addRow(tr("Algorithm"), algorithm_);
    form->addRow(tr("Budget"), budget_);
    form->addRow(tr("Draws"), robust_);
    form->addRow(tr("Over the draws"), aggregate_);
    form->addRow(tr("Seed"), seed_);
    form->addRow(tr("Run duration"), duration_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(form);
    layout->addWidget(free_, 1);
    layout->addWidget(cost_);
    connect(controller_, &QComboBox::currentIndexChanged, this, [this] { fillFree(); });
    connect(algorithm_, &QComboBox::currentIndexChanged, this, [this] { onAlgorithm(); });
    onAlgorithm();
}

void TuneForm::setBase(const core::Scenario& base)
{
    base_ = base;
    const QString was = controller_->currentData().toString();
    {
        const QSignalBlocker block(controller_);
        controller_->clear();
        // Every controller a lane of the base holds, baselines included (the tuner frees any of them).
        for (const core::ControllerKind& k : core::controllerKinds())
            if (core::findLane(base_, k.id))
                controller_->addItem(QString::fromUtf8(k.displayName.data(), qsizetype(k.displayName.size())),
                                     QString::fromUtf8(k.id.data(), qsizetype(k.id.size())));
        if (core::findLane(base_, "hrsmc") && core::findLane(base_, "hrfsmc")) {
            controller_->addItem(tr("Both (shared surfaces)"), QStringLiteral("both"));
            controller_->setItemData(controller_->count() - 1,
                                     tr("HRSMC and HRFSMC tuned together: one set of c, λ, k, d̄ for both lanes, "
                                        "each with its own switching parameters; the cost is the mean of the two"),
                                     Qt::ToolTipRole);
        }
        const int keep = controller_->findData(was.isEmpty() ? QStringLiteral("hrfsmc") : was);
        controller_->setCurrentIndex(keep >= 0 ? keep : 0);
    }
    duration_->setValue(base_.duration);
    fillFree();
}

void TuneForm::fillFree()
{
    std::set<QString> checked;
    for (int r = 0; r < free_->rowCount(); ++r)
        if (free_->item(r, 0)->checkState() == Qt::Checked)
            checked.insert(free_->item(r, 0)->data(Qt::UserRole).toString());
    const bool first = free_->rowCount() == 0;
    free_->setRowCount(0);
    const std::string id = controller_->currentData().toString().toStdString();
    const bool both = id == "both";
    // The tuned lanes: one, or HRSMC's and HRFSMC's together (the shared surfaces).
    std::vector<std::string> ids = both ? std::vector<std::string>{"hrsmc", "hrfsmc"} : std::vector<std::string>{id};
    core::Scenario lone = base_;
    lone.lanes.clear();
    std::vector<std::size_t> lanes;
    for (const std::string& c : ids) {
        const auto lane = core::findLane(base_, c);
        if (!lane) return;
        lanes.push_back(lone.lanes.size());
        lone.lanes.push_back(base_.lanes[*lane]);
    }
    const int n = lone.lanes[0].params.n;
    for (const std::string& name : core::parameterNames(n)) {
        QStringList readers;
        for (const std::string& c : ids)
            if (core::controllerReads(c, name)) readers << QString::fromStdString(c).toUpper();
        if (readers.isEmpty()) continue;
        // The tuner's own default range for this base (a parameter it cannot free is left out).
        auto space = core::TuneSpace::make(lone, lanes, {{name, std::nullopt, std::nullopt}});
        if (!std::holds_alternative<core::TuneSpace>(space)) continue;
        const auto [lo, hi] = std::get<core::TuneSpace>(space).parameterBounds(name);
        const QString q = QString::fromStdString(name);
        // By default what `hsmc-cli tune` frees: the slopes, lambda1, k and the switching gain(s).
        const bool byDefault = (name.size() >= 2 && name[0] == 'c' && name[1] >= '1' && name[1] <= '9') ||
                               name == "lambda1" || name == "k" || (name == "k1" && id != "hrsmc") ||
                               (name == "eta" && id != "hrfsmc");
        // Both controllers: say whose a parameter is (shared by both, or one lane's own).
        const QString label = !both                 ? q
                              : readers.size() == 2 ? tr("%1 (shared)").arg(q)
                                                    : tr("%1 (%2 only)").arg(q, readers.front());
        const int r = free_->rowCount();
        free_->insertRow(r);
        free_->setItem(r, 0, checkItem(label, q, first ? byDefault : checked.count(q) > 0));
        free_->setItem(r, 1, rangeItem(num(lo)));
        free_->setItem(r, 2, rangeItem(num(hi)));
        if (name == "p1" && id != "hrsmc") {
            // All seven peaks at once, encoded so they stay ordered: the tuner sets their ranges.
            const int p = free_->rowCount();
            free_->insertRow(p);
            auto* all = checkItem(tr("peaks (p1 … p7, kept in order)"), QStringLiteral("peaks"),
                                  !first && checked.count(QStringLiteral("peaks")) > 0);
            all->setToolTip(tr("Frees the seven fuzzy peaks together; they never pass each other"));
            free_->setItem(p, 0, all);
            for (int c = 1; c <= 2; ++c) {
                auto* auto_ = new QTableWidgetItem(tr("auto"));
                auto_->setFlags(Qt::ItemIsEnabled);
                free_->setItem(p, c, auto_);
            }
        }
    }
}

void TuneForm::onAlgorithm()
{
    if (costTouched_) return;
    const bool multi = algorithm_->currentData().toString() == QStringLiteral("nsga2");
    // The CLI's defaults: a weighted sum, or NSGA-II's two objectives.
    if (multi)
        setCost({{core::TuneMetric::SettlingTime, 1.0}, {core::TuneMetric::Chattering, 1.0}});
    else
        setCost({{core::TuneMetric::Iae, 1.0}, {core::TuneMetric::Chattering, 0.001}});
    costTouched_ = false;
}

void TuneForm::setFree(const QStringList& names)
{
    for (int r = 0; r < free_->rowCount(); ++r)
        free_->item(r, 0)->setCheckState(
            names.contains(free_->item(r, 0)->data(Qt::UserRole).toString()) ? Qt::Checked : Qt::Unchecked);
}

void TuneForm::setCost(const std::vector<core::CostTerm>& terms)
{
    for (int r = 0; r < cost_->rowCount(); ++r) {
        auto it =
            std::find_if(terms.begin(), terms.end(), [&](const core::CostTerm& t) { return t.metric == kMetrics[r]; });
        cost_->item(r, 0)->setCheckState(it != terms.end() ? Qt::Checked : Qt::Unchecked);
        if (it != terms.end()) cost_->item(r, 1)->setText(num(it->weight));
    }
    costTouched_ = true;
}

void TuneForm::setAlgorithm(core::TuneAlgorithm a)
{
    algorithm_->setCurrentIndex(algorithm_->findData(QString::fromUtf8(core::toString(a).data())));
}

std::optional<core::TuneSetup> TuneForm::setup(QString* error) const
{
    core::TuneSetup s;
    s.base = base_;
    s.base.duration = duration_->value();
    const std::string id = controller_->currentData().toString().toStdString();
    const bool both = id == "both";
    const auto lane = core::findLane(base_, both ? "hrsmc" : id);
    const auto second = both ? core::findLane(base_, "hrfsmc") : std::nullopt;
    if (!lane || (both && !second)) {
        *error = tr("The scenario has no lane to tune.");
        return std::nullopt;
    }
    s.lane = *lane;
    s.sharedLane = second;
    for (int r = 0; r < free_->rowCount(); ++r) {
        const QTableWidgetItem* item = free_->item(r, 0);
        if (item->checkState() != Qt::Checked) continue;
        const QString name = item->data(Qt::UserRole).toString();
        if (name == QStringLiteral("peaks")) {
            s.free.push_back({"peaks", std::nullopt, std::nullopt});
            continue;
        }
        const QTableWidgetItem* from = free_->item(r, 1);
        const QTableWidgetItem* to = free_->item(r, 2);
        const auto lo = readNumber(from);
        const auto hi = readNumber(to);
        if (!lo || !hi) {
            *error = tr("%1: from and to must be numbers").arg(name);
            return std::nullopt;
        }
        s.free.push_back({name.toStdString(), untouched(from) ? std::nullopt : lo, untouched(to) ? std::nullopt : hi});
    }
    if (s.free.empty()) {
        *error = tr("Check at least one free parameter.");
        return std::nullopt;
    }
    for (int r = 0; r < cost_->rowCount(); ++r) {
        if (cost_->item(r, 0)->checkState() != Qt::Checked) continue;
        const auto w = readNumber(cost_->item(r, 1));
        if (!w) {
            *error = tr("%1: the weight must be a number").arg(cost_->item(r, 0)->text());
            return std::nullopt;
        }
        s.cost.terms.push_back({kMetrics[r], *w});
    }
    s.cost.over = *core::aggregateFromString(aggregate_->currentData().toString().toStdString());
    s.robust = static_cast<std::size_t>(robust_->value());
    s.algorithm = *core::tuneAlgorithmFromString(algorithm_->currentData().toString().toStdString());
    s.budget = static_cast<std::size_t>(budget_->value());
    s.seed = static_cast<std::uint64_t>(seed_->value());
    return s;
}

}  // namespace hsmc::ui
