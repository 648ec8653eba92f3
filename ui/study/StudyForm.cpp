// SPDX-License-Identifier: MIT
#include "StudyForm.h"

#include "QtText.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QRegularExpressionValidator>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace hsmc::ui {

namespace {
using io::qs;

QDoubleSpinBox* valueBox()
{
    // A wide range and many decimals: the form shows what the user typed and core::validate says
    // what is wrong with it, rather than the box quietly clamping it.
    auto* b = new QDoubleSpinBox;
    b->setRange(-1e9, 1e9);
    b->setDecimals(4);
    b->setAccelerated(true);
    // Sized for everyday values, not for the range's ends (which would make the form very wide).
    b->setMinimumWidth(80);
    b->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    return b;
}

std::string nameOf(const QComboBox* box)
{
    return box->currentData().toString().toStdString();
}
}  // namespace

StudyForm::StudyForm(QWidget* parent) : QWidget(parent)
{
    auto* top = new QVBoxLayout(this);
    top->setContentsMargins(0, 0, 0, 0);
    auto* head = new QFormLayout;
    form_ = new QComboBox;
    form_->setObjectName(QStringLiteral("studyForm"));
    form_->addItem(tr("Grid: one or two axes"));
    form_->addItem(tr("Monte-Carlo: random draws"));
    form_->setToolTip(
        tr("A grid runs every point of one or two axes and draws maps; Monte-Carlo runs N random "
           "draws of the chosen variables and draws their distributions"));
    head->addRow(tr("Study"), form_);
    top->addLayout(head);

    pages_ = new QStackedWidget;
    pages_->addWidget(buildGrid());
    pages_->addWidget(buildMonteCarlo());
    top->addWidget(pages_);
    connect(form_, &QComboBox::currentIndexChanged, pages_, &QStackedWidget::setCurrentIndex);

    auto* common = new QFormLayout;
    // Any 64-bit seed a study file may hold, typed as digits (a spin box stops at 2^31 − 1).
    seed_ = new QLineEdit;
    seed_->setObjectName(QStringLiteral("studySeed"));
    seed_->setValidator(new QRegularExpressionValidator(QRegularExpression(QStringLiteral("[0-9]{1,20}")), seed_));
    seed_->setToolTip(tr("The study's seed: the random draws and, with the box below, each cell's disturbance"));
    common->addRow(tr("Seed"), seed_);
    perCellSeed_ = new QCheckBox(tr("Each cell its own disturbance"));
    perCellSeed_->setObjectName(QStringLiteral("studyPerCellSeed"));
    perCellSeed_->setToolTip(
        tr("On: every cell draws its own disturbance sequence from the study's seed. Off: every "
           "cell meets the base scenario's disturbance, so the map compares points on one "
           "sequence"));
    common->addRow(QString(), perCellSeed_);
    settle_ = valueBox();
    settle_->setObjectName(QStringLiteral("studySettle"));
    settle_->setSuffix(tr(" s"));
    settle_->setDecimals(2);
    settle_->setToolTip(
        tr("A run succeeds when it reaches its duration without diverging, falling or a singular "
           "law, and every position has settled within this time"));
    common->addRow(tr("Settle within"), settle_);
    metric_ = new QComboBox;
    metric_->setObjectName(QStringLiteral("studyMetric"));
    for (core::StudyMetric m : core::kStudyMetrics) {
        const QString unit = qs(core::metricUnit(m));
        metric_->addItem(
            unit.isEmpty() ? qs(core::metricLabel(m)) : QStringLiteral("%1 (%2)").arg(qs(core::metricLabel(m)), unit),
            static_cast<int>(m));
    }
    metric_->setToolTip(tr("What the maps are coloured by; changing it recolours without running again"));
    common->addRow(tr("Colour by"), metric_);
    connect(metric_, &QComboBox::currentIndexChanged, this, [this] { emit metricChanged(metric()); });
    top->addLayout(common);

    core::StudySpec defaults;
    seed_->setText(QString::number(defaults.seed));
    perCellSeed_->setChecked(defaults.perCellSeed);
    settle_->setValue(defaults.success.settleWithin);
}

QWidget* StudyForm::buildGrid()
{
    auto* page = new QWidget;
    auto* g = new QGridLayout(page);
    g->setContentsMargins(0, 0, 0, 0);
    const QString axisNames[2] = {tr("x axis"), tr("y axis")};
    for (int i = 0; i < 2; ++i) {
        AxisRow& r = axes_[i];
        const int row = i * 3;
        if (i == 1) {
            r.on = new QCheckBox(axisNames[i]);
            r.on->setObjectName(QStringLiteral("studyAxis2"));
            r.on->setChecked(true);
            r.on->setToolTip(tr("Off: a one-axis study (its maps are one row of cells)"));
            g->addWidget(r.on, row, 0);
        } else {
            g->addWidget(new QLabel(axisNames[i]), row, 0);
        }
        r.name = new QComboBox;
        r.name->setObjectName(QStringLiteral("studyAxisName%1").arg(i + 1));
        r.name->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        r.name->setMinimumContentsLength(16);
        g->addWidget(r.name, row, 1, 1, 3);
        r.lo = valueBox();
        r.lo->setObjectName(QStringLiteral("studyAxisFrom%1").arg(i + 1));
        r.hi = valueBox();
        r.hi->setObjectName(QStringLiteral("studyAxisTo%1").arg(i + 1));
        g->addWidget(new QLabel(tr("from")), row + 1, 0);
        g->addWidget(r.lo, row + 1, 1);
        g->addWidget(new QLabel(tr("to")), row + 1, 2);
        g->addWidget(r.hi, row + 1, 3);
        r.points = new QSpinBox;
        r.points->setObjectName(QStringLiteral("studyAxisPoints%1").arg(i + 1));
        r.points->setRange(2, 1024);
        r.points->setValue(16);
        r.points->setSuffix(tr(" points"));
        r.points->setToolTip(tr("Resolution: the number of values from 'from' to 'to', both included"));
        r.spacing = new QComboBox;
        r.spacing->addItem(tr("linear"), static_cast<int>(core::Spacing::Linear));
        r.spacing->addItem(tr("log"), static_cast<int>(core::Spacing::Log));
        r.spacing->setToolTip(tr("Log spacing needs both ends above zero"));
        g->addWidget(r.points, row + 2, 1);
        g->addWidget(r.spacing, row + 2, 3);
        connect(r.name, &QComboBox::activated, this, [this, i] { defaultRange(axes_[i]); });
        if (r.on)
            connect(r.on, &QCheckBox::toggled, this, [r](bool on) {
                for (QWidget* w :
                     {static_cast<QWidget*>(r.name), static_cast<QWidget*>(r.lo), static_cast<QWidget*>(r.hi),
                      static_cast<QWidget*>(r.points), static_cast<QWidget*>(r.spacing)})
                    w->setEnabled(on);
            });
    }
    g->setRowStretch(6, 1);
    return page;
}

QWidget* StudyForm::buildMonteCarlo()
{
    auto* page = new QWidget;
    auto* g = new QGridLayout(page);
    g->setContentsMargins(0, 0, 0, 0);
    runs_ = new QSpinBox;
    runs_->setObjectName(QStringLiteral("studyRuns"));
    runs_->setRange(1, static_cast<int>(core::kMaxStudyCells));
    runs_->setValue(200);
    runs_->setToolTip(tr("N: how many random draws (each one run of every controller)"));
    g->addWidget(new QLabel(tr("Runs N")), 0, 0);
    g->addWidget(runs_, 0, 1, 1, 2);
    for (int i = 0; i < kRandomRows; ++i) {
        RandomRow& r = random_[i];
        const int row = 1 + i * 2;
        r.on = new QCheckBox;
        r.on->setChecked(i == 0);
        r.on->setToolTip(tr("Vary this variable"));
        r.name = new QComboBox;
        r.name->setObjectName(QStringLiteral("studyRandomName%1").arg(i + 1));
        r.name->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        r.name->setMinimumContentsLength(16);
        r.kind = new QComboBox;
        r.kind->addItem(tr("uniform from … to"), static_cast<int>(core::DistributionKind::Uniform));
        r.kind->addItem(tr("normal, mean … sd"), static_cast<int>(core::DistributionKind::Normal));
        r.a = valueBox();
        r.b = valueBox();
        g->addWidget(r.on, row, 0);
        g->addWidget(r.name, row, 1, 1, 2);
        g->addWidget(r.kind, row + 1, 0);
        g->addWidget(r.a, row + 1, 1);
        g->addWidget(r.b, row + 1, 2);
        connect(r.name, &QComboBox::activated, this, [this, i] { defaultDistribution(random_[i]); });
        connect(r.kind, &QComboBox::activated, this, [this, i] { defaultDistribution(random_[i]); });
    }
    g->setRowStretch(1 + 2 * kRandomRows, 1);
    return page;
}

void StudyForm::fillNames(QComboBox* box)
{
    const QString keep = box->currentData().toString();
    const QSignalBlocker block(box);
    box->clear();
    for (const core::StudyVariableInfo& v : variables_) {
        const QString unit = qs(v.unit);
        box->addItem(unit.isEmpty() ? qs(v.label) : QStringLiteral("%1 [%2]").arg(qs(v.label), unit),
                     QString::fromStdString(v.name));
        box->setItemData(box->count() - 1, QString::fromStdString(v.name), Qt::ToolTipRole);
    }
    const int at = box->findData(keep);
    box->setCurrentIndex(at >= 0 ? at : 0);
}

void StudyForm::setPlant(const std::string& plantId)
{
    if (plantId == plant_) return;
    plant_ = plantId;
    variables_ = core::studyVariables(plantId);
    for (int i = 0; i < 2; ++i) {
        fillNames(axes_[i].name);
        if (axes_[i].name->count() > i) {
            if (axes_[i].name->currentIndex() == 0 && i == 1) axes_[i].name->setCurrentIndex(1);
            defaultRange(axes_[i]);
        }
    }
    for (RandomRow& r : random_) {
        fillNames(r.name);
        defaultDistribution(r);
    }
}

void StudyForm::defaultRange(const AxisRow& row)
{
    const auto v = core::studyVariable(plant_, nameOf(row.name));
    if (!v) return;
    row.lo->setValue(v->lo);
    row.hi->setValue(v->hi);
}

void StudyForm::defaultDistribution(const RandomRow& row)
{
    const auto v = core::studyVariable(plant_, nameOf(row.name));
    if (!v) return;
    if (row.kind->currentData().toInt() == static_cast<int>(core::DistributionKind::Uniform)) {
        row.a->setValue(v->lo);
        row.b->setValue(v->hi);
    } else {
        // Normal: centred on the range with ±2 sd spanning it, so ~95 % of the draws fall inside.
        row.a->setValue((v->lo + v->hi) / 2.0);
        row.b->setValue((v->hi - v->lo) / 4.0);
    }
}

void StudyForm::selectName(QComboBox* box, const std::string& name)
{
    int at = box->findData(QString::fromStdString(name));
    if (at < 0) {
        // A name the file has and the picker does not list: shown as it is, so spec() keeps it
        // and validate() says what is wrong with it.
        box->addItem(QString::fromStdString(name), QString::fromStdString(name));
        at = box->count() - 1;
    }
    box->setCurrentIndex(at);
}

void StudyForm::setSpec(const core::StudySpec& s, core::StudyMetric metric)
{
    setPlant(s.base.plant);
    form_->setCurrentIndex(s.form == core::StudyForm::Grid ? 0 : 1);
    if (s.form == core::StudyForm::Grid) {
        axes_[1].on->setChecked(s.axes.size() > 1);
        for (std::size_t i = 0; i < s.axes.size() && i < 2; ++i) {
            const core::GridAxis& a = s.axes[i];
            selectName(axes_[i].name, a.name);
            axes_[i].lo->setValue(a.lo);
            axes_[i].hi->setValue(a.hi);
            axes_[i].points->setValue(a.points);
            axes_[i].spacing->setCurrentIndex(a.spacing == core::Spacing::Linear ? 0 : 1);
        }
    } else {
        runs_->setValue(static_cast<int>(s.runs));
        for (int i = 0; i < kRandomRows; ++i) {
            const bool on = static_cast<std::size_t>(i) < s.random.size();
            random_[i].on->setChecked(on);
            if (!on) continue;
            const core::RandomVariable& v = s.random[static_cast<std::size_t>(i)];
            selectName(random_[i].name, v.name);
            random_[i].kind->setCurrentIndex(v.kind == core::DistributionKind::Uniform ? 0 : 1);
            random_[i].a->setValue(v.a);
            random_[i].b->setValue(v.b);
        }
    }
    seed_->setText(QString::number(s.seed));
    perCellSeed_->setChecked(s.perCellSeed);
    settle_->setValue(s.success.settleWithin);
    metric_->setCurrentIndex(metric_->findData(static_cast<int>(metric)));
}

core::StudySpec StudyForm::spec(const core::Scenario& base) const
{
    core::StudySpec s;
    s.base = base;
    s.form = form_->currentIndex() == 0 ? core::StudyForm::Grid : core::StudyForm::MonteCarlo;
    if (s.form == core::StudyForm::Grid) {
        for (int i = 0; i < 2; ++i) {
            const AxisRow& r = axes_[i];
            if (r.on && !r.on->isChecked()) continue;
            core::GridAxis a;
            a.name = nameOf(r.name);
            a.lo = r.lo->value();
            a.hi = r.hi->value();
            a.points = r.points->value();
            a.spacing = static_cast<core::Spacing>(r.spacing->currentData().toInt());
            s.axes.push_back(a);
        }
    } else {
        s.runs = static_cast<std::size_t>(runs_->value());
        for (const RandomRow& r : random_) {
            if (!r.on->isChecked()) continue;
            s.random.push_back({nameOf(r.name), static_cast<core::DistributionKind>(r.kind->currentData().toInt()),
                                r.a->value(), r.b->value()});
        }
    }
    s.seed = seed_->text().toULongLong();  // problem() says when the text is not a seed
    s.perCellSeed = perCellSeed_->isChecked();
    s.success.settleWithin = settle_->value();
    return s;
}

std::optional<QString> StudyForm::problem() const
{
    bool ok = false;
    seed_->text().toULongLong(&ok);
    if (!ok) return tr("the seed must be a whole number from 0 to 18446744073709551615, not '%1'").arg(seed_->text());
    return std::nullopt;
}

core::StudyMetric StudyForm::metric() const
{
    return static_cast<core::StudyMetric>(metric_->currentData().toInt());
}

}  // namespace hsmc::ui
