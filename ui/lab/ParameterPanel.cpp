// SPDX-License-Identifier: MIT
#include "ParameterPanel.h"

#include "sim/TruePlant.h"

#include "LanePicker.h"
#include "ParameterSlider.h"
#include "ParameterSpec.h"

#include "widgets/LaneLabels.h"

#include "io/TextFormat.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

namespace {
// After the user lets go of a slider: by then the simulation has reported the last value applied.
constexpr int kResyncAfterReleaseMs = 100;

QGroupBox* group(const QString& title, QWidget* parent)
{
    auto* box = new QGroupBox(title, parent);
    auto* grid = new QGridLayout(box);
    grid->setContentsMargins(6, 4, 6, 4);
    grid->setHorizontalSpacing(6);
    grid->setVerticalSpacing(3);
    grid->setColumnStretch(1, 1);
    return box;
}
}  // namespace

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("parameterPanel"));
    layout_ = new QVBoxLayout(this);
    layout_->setContentsMargins(4, 4, 4, 4);

    lanePicker_ = new LanePicker(this);
    layout_->addWidget(lanePicker_);
    auto* top = new QFormLayout;
    targetBox_ = new QComboBox(this);
    targetBox_->setObjectName(QStringLiteral("targetBox"));
    targetBox_->addItem(tr("Both controllers"));
    const core::Scenario lanes;  // core's default pair until setScenario names the lanes
    targetBox_->addItem(tr("%1 only").arg(laneName(laneKind(lanes, 0))));
    targetBox_->addItem(tr("%1 only").arg(laneName(laneKind(lanes, 1))));
    targetBox_->setToolTip(
        tr("Which lane an edit applies to. Both (default) keeps the comparison fair: a parameter both "
           "lanes' controllers read gets the same value in both."));
    top->addRow(tr("Apply to"), targetBox_);
    layout_->addLayout(top);
    connect(targetBox_, &QComboBox::currentIndexChanged, this, [this] { showControls(); });

    error_ = new QLabel(this);
    error_->setObjectName(QStringLiteral("parameterError"));
    error_->setWordWrap(true);
    error_->setStyleSheet(
        QStringLiteral("QLabel { color: #b00020; background: #fde7ea; border: 1px solid #f3b5be;"
                       " border-radius: 3px; padding: 3px; }"));
    error_->hide();
    layout_->addWidget(error_);

    notice_ = new QLabel(this);
    notice_->setObjectName(QStringLiteral("parameterNotice"));
    notice_->setWordWrap(true);
    notice_->setStyleSheet(
        QStringLiteral("QLabel { color: #6d4c00; background: #fff4d6; border: 1px solid #f0d38a;"
                       " border-radius: 3px; padding: 3px; }"));
    notice_->hide();
    layout_->addWidget(notice_);
    noticeTimer_ = new QTimer(this);
    noticeTimer_->setSingleShot(true);
    noticeTimer_->setInterval(10000);
    connect(noticeTimer_, &QTimer::timeout, notice_, &QWidget::hide);
}

void ParameterPanel::showNotice(const QString& message)
{
    notice_->setText(message);
    notice_->setVisible(!message.isEmpty());
    if (!message.isEmpty()) noticeTimer_->start();
}

QString ParameterPanel::notice() const
{
    return notice_->isVisible() ? notice_->text() : QString();
}

Target ParameterPanel::target() const
{
    switch (targetBox_->currentIndex()) {
        case 1:
            return Target::Hrsmc;
        case 2:
            return Target::Hrfsmc;
        default:
            return Target::Both;
    }
}

const core::ControllerParams& ParameterPanel::shown() const
{
    return target() == Target::Hrfsmc ? applied_[1] : applied_[0];
}

ParameterSlider* ParameterPanel::addSlider(QWidget* box, const QString& name, const QString& label, const QString& unit,
                                           double min, double max, int decimals, bool log, const QString& tooltip)
{
    auto* grid = static_cast<QGridLayout*>(box->layout());
    const int row = grid->rowCount();
    auto* l = new QLabel(label, box);
    l->setToolTip(tooltip);
    auto* s = new ParameterSlider(name, {min, max, decimals, log}, unit, tooltip, box);
    grid->addWidget(l, row, 0);
    grid->addWidget(s, row, 1);
    controls_.insert(name, s);
    labels_.insert(name, l);
    connect(s, &ParameterSlider::clamped, this,
            [this, label, unit](const QString&, double typed, double clamped, double lo, double hi) {
                const QString u = unit.isEmpty() ? QString() : QStringLiteral(" ") + unit;
                showNotice(tr("%1: %2%5 is outside %3 … %4%5 — clamped to %6%5.")
                               .arg(label)
                               .arg(typed, 0, 'g', 6)
                               .arg(lo, 0, 'g', 6)
                               .arg(hi, 0, 'g', 6)
                               .arg(u)
                               .arg(clamped, 0, 'g', 6));
            });
    connect(s, &ParameterSlider::released, this, [this](const QString& key) {
        emit sliderReleased(key);
        QTimer::singleShot(kResyncAfterReleaseMs, this, [this] { showControls(); });
    });
    connect(s, &ParameterSlider::edited, this, [this](const QString& key, double v) {
        updateBadges();  // the badge follows the control at once; the report confirms it
        if (key == QStringLiteral("amplitude") || key == QStringLiteral("ts")) {
            core::SimulationConfig c = sim_;
            if (key == QStringLiteral("amplitude"))
                c.amplitude = v;
            else
                c.ts = v * 1e-3;  // the control shows ms
            emit simulationEdited(c);
            return;
        }
        emit parameterEdited(target(), key, v);
    });
    return s;
}

void ParameterPanel::setScenario(const core::Scenario& s, std::shared_ptr<const core::Plant> plant)
{
    plant_ = std::move(plant);
    applied_[0] = s.lanes[0].params;
    applied_[1] = s.lanes[1].params;
    sim_ = s.sim;
    const QString lane[2] = {laneName(laneKind(s, 0)), laneName(laneKind(s, 1))};
    lanes_[0] = s.lanes[0].controller;
    lanes_[1] = s.lanes[1].controller;
    lanePicker_->setScenario(s);
    {
        const QSignalBlocker b(targetBox_);
        targetBox_->setItemText(1, tr("%1 only").arg(lane[0]));
        targetBox_->setItemText(2, tr("%1 only").arg(lane[1]));
    }
    controls_.clear();
    labels_.clear();
    groups_.clear();
    badges_.clear();
    badgeRows_.clear();
    badgesBeside_ = true;
    delete body_;
    body_ = new QWidget(this);
    auto* v = new QVBoxLayout(body_);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(4);
    layout_->insertWidget(4, body_);  // below the lanes, the target selector, the error and the notice lines

    // A plant that is not its model says so where the gains are tuned (showTruePlant).
    truthNotice_ = new QLabel(body_);
    truthNotice_->setObjectName(QStringLiteral("truePlantNotice"));
    truthNotice_->setWordWrap(true);
    truthNotice_->setTextFormat(Qt::PlainText);
    truthNotice_->setToolTip(
        tr("Both controllers compute with the model's parameters; the simulation advances the "
           "true plant, the same for both (the Real plant tab edits it)."));
    truthNotice_->setStyleSheet(
        QStringLiteral("QLabel { color: #4a3300; background: #fff4d6; border: 1px solid "
                       "#e0c070; border-radius: 3px; padding: 3px; }"));
    v->addWidget(truthNotice_);

    const int n = s.lanes[0].params.n;
    // Every parameter of the controllers for this n, each from its spec (ParameterSpec); which of
    // them a lane's controller reads decides what is shown (showControls).
    const core::ControllerParams defaults = plant_ ? core::paperParams(*plant_) : s.lanes[0].params;
    auto* surfaces = group(tr("Sliding surfaces"), body_);
    auto* law = group(tr("Reaching law"), body_);
    auto* fuzzy = group(tr("Fuzzy switching gain"), body_);
    QMap<QString, QGroupBox*> others;
    std::vector<QGroupBox*> otherOrder;
    for (const std::string& name : core::parameterNames(n)) {
        // A control for what a lane's controller reads; which lane's it shows is showControls'.
        if (!core::controllerReads(lanes_[0], name) && !core::controllerReads(lanes_[1], name)) continue;
        const double paper = core::getParameter(defaults, name).value_or(0.0);
        const ParameterSpec spec = parameterSpec(name, plant_.get(), paper, lane);
        QGroupBox* box = nullptr;
        switch (spec.group) {
            case ParameterSpec::Group::None:
                continue;
            case ParameterSpec::Group::Surfaces:
                box = surfaces;
                break;
            case ParameterSpec::Group::Law:
                box = law;
                break;
            case ParameterSpec::Group::Fuzzy:
                box = fuzzy;
                break;
            case ParameterSpec::Group::Other:
                box = others.value(spec.groupTitle, nullptr);
                if (!box) {
                    box = group(spec.groupTitle, body_);
                    others.insert(spec.groupTitle, box);
                    otherOrder.push_back(box);
                }
                break;
        }
        const QString key = QString::fromStdString(name);
        addSlider(box, key, spec.label, spec.unit, spec.range.min, spec.range.max, spec.range.decimals, spec.range.log,
                  spec.tooltip);
        if (box == surfaces && name[0] == 'c') addBadge(surfaces, key);
    }
    surfaces_ = surfaces;
    surfaces->installEventFilter(this);
    v->addWidget(surfaces);
    {
        auto* grid = static_cast<QGridLayout*>(law->layout());
        const int row = grid->rowCount();
        auto* l = new QLabel(tr("Mismatch term"), law);
        mismatchBox_ = new QComboBox(law);
        mismatchBox_->setObjectName(QStringLiteral("mismatchBox"));
        mismatchBox_->addItem(tr("sgn (default)"));
        mismatchBox_->addItem(tr("sat (smoothed)"));
        mismatchBox_->addItem(tr("none (paper's figures)"));
        const QString tip =
            tr("How the lumped bound D enters the law (Help ▸ The method). With sgn both controllers keep a "
               "residual square wave in u of about D/|Σαᵢbᵢ|; sat or none remove it, which is what "
               "the paper's fuzzy-gain figures show.\n"
               "sgn: −D·sgn(Sₙ), Lyapunov-consistent (default). sat: −D·sat(Sₙ/S_scale). "
               "none: dropped, as in the paper's figures.");
        l->setToolTip(tip);
        mismatchBox_->setToolTip(tip);
        grid->addWidget(l, row, 0);
        grid->addWidget(mismatchBox_, row, 1, 1, 2);
        connect(mismatchBox_, &QComboBox::activated, this, [this](int i) {
            const core::MismatchTerm m =
                i == 1 ? core::MismatchTerm::Sat : (i == 2 ? core::MismatchTerm::None : core::MismatchTerm::Sgn);
            emit mismatchEdited(target(), m);
        });
    }
    v->addWidget(law);
    v->addWidget(fuzzy);
    for (QGroupBox* box : otherOrder) v->addWidget(box);
    groups_ = {surfaces, law, fuzzy};
    groups_.insert(groups_.end(), otherOrder.begin(), otherOrder.end());

    auto* run = group(tr("Disturbance and sampling"), body_);
    {
        auto* grid = static_cast<QGridLayout*>(run->layout());
        disturbanceBox_ = new QCheckBox(tr("Disturbance dᵢ = A·(2r − 1)"), run);
        disturbanceBox_->setObjectName(QStringLiteral("disturbanceBox"));
        disturbanceBox_->setToolTip(
            tr("A random mismatch dᵢ = A·(2r − 1), r uniform in [0, 1), drawn anew every sample. Both controllers "
               "see the same sequence (same seed): the comparison is fair."));
        grid->addWidget(disturbanceBox_, 0, 0, 1, 3);
        connect(disturbanceBox_, &QCheckBox::toggled, this, [this](bool on) {
            core::SimulationConfig c = sim_;
            c.disturbance = on;
            emit simulationEdited(c);
        });
    }
    addSlider(run, QStringLiteral("amplitude"), QStringLiteral("A"), QString(), 0.0, 1.0, 3, false,
              tr("Amplitude of the mismatch dᵢ (rad/s² or m/s²). The controllers assume d̄ᵢ; try A above d̄ᵢ."));
    {
        auto* grid = static_cast<QGridLayout*>(run->layout());
        const int row = grid->rowCount();
        auto* l = new QLabel(tr("Seed"), run);
        seedBox_ = new QSpinBox(run);
        seedBox_->setObjectName(QStringLiteral("seedBox"));
        seedBox_->setRange(0, 999999999);
        seedBox_->setKeyboardTracking(false);
        seedBox_->setToolTip(tr("Seed of the disturbance generator: the same seed gives the same run."));
        l->setToolTip(seedBox_->toolTip());
        grid->addWidget(l, row, 0);
        grid->addWidget(seedBox_, row, 1, 1, 2);
        connect(seedBox_, &QSpinBox::valueChanged, this, [this](int seed) {
            core::SimulationConfig c = sim_;
            c.seed = static_cast<std::uint64_t>(seed);
            emit simulationEdited(c);
        });
    }
    addSlider(run, QStringLiteral("ts"), QStringLiteral("Ts"), tr("ms"), 0.1, 10.0, 2, true,
              tr("Control sample period: u is computed every Ts and held (zero-order hold). A longer Ts "
                 "widens the chattering band."));
    v->addWidget(run);
    v->addStretch(1);
    showScenario(s);
    showTruePlant(s.truePlant);
}

void ParameterPanel::showTruePlant(const core::TruePlant& truth)
{
    trueBounds_.reset();
    if (!plant_ || !truthNotice_) return;
    truthNotice_->setText(
        tr("⚙ True plant, not the model: %1.").arg(QString::fromStdString(core::describe(truth, *plant_))));
    truthNotice_->setVisible(!truth.ideal());
    try {
        if (!truth.exactModel()) trueBounds_ = core::makeTruePlant(plant_, truth)->slopeBounds();
    } catch (const std::exception&) {
        // The bridge accepted it, so it makes a plant; without one there is no true bound to show.
    }
    updateBadges();
}

void ParameterPanel::showScenario(const core::Scenario& s)
{
    applied_[0] = s.lanes[0].params;
    applied_[1] = s.lanes[1].params;
    sim_ = s.sim;
    showControls();
}

void ParameterPanel::showApplied(int lane, const core::ControllerParams& params)
{
    if (lane < 0 || lane > 1) return;
    // A report of a plant replaced since (another n) does not fit these controls.
    if (params.n != applied_[lane].n) return;
    applied_[lane] = params;
    showControls();
}

void ParameterPanel::showHeld(const core::SimulationConfig& sim)
{
    sim_ = sim;
    showControls();
}

void ParameterPanel::showSimulation(const core::SimulationConfig& sim)
{
    sim_ = sim;
}

void ParameterPanel::showControls()
{
    const core::ControllerParams& p = shown();
    for (auto it = controls_.begin(); it != controls_.end(); ++it) {
        const QString& key = it.key();
        if (key == QStringLiteral("amplitude"))
            it.value()->setValue(sim_.amplitude);
        else if (key == QStringLiteral("ts"))
            it.value()->setValue(sim_.ts * 1e3);
        else {
            // Shown when a lane the edits go to reads it; its value from the first such lane.
            const std::string name = key.toStdString();
            int from = -1;
            for (int lane = 0; lane < 2 && from < 0; ++lane)
                if (targets(lane) && core::controllerReads(lanes_[lane], name)) from = lane;
            setRowVisible(key, from >= 0);
            if (auto v = core::getParameter(from >= 0 ? applied_[from] : p, name)) it.value()->setValue(*v);
        }
    }
    for (QGroupBox* box : groups_) {
        bool any = false;
        for (auto it = controls_.begin(); it != controls_.end() && !any; ++it)
            any = it.value()->parentWidget() == box && !it.value()->isHidden();
        box->setVisible(any);
    }
    if (mismatchBox_) {
        const QSignalBlocker b(mismatchBox_);
        mismatchBox_->setCurrentIndex(p.mismatch == core::MismatchTerm::Sat    ? 1
                                      : p.mismatch == core::MismatchTerm::None ? 2
                                                                               : 0);
    }
    if (disturbanceBox_) {
        const QSignalBlocker b(disturbanceBox_);
        disturbanceBox_->setChecked(sim_.disturbance);
    }
    if (seedBox_) {
        const QSignalBlocker b(seedBox_);
        seedBox_->setValue(static_cast<int>(std::min<std::uint64_t>(sim_.seed, 999999999)));
    }
    updateBadges();
}

bool ParameterPanel::targets(int lane) const
{
    const Target t = target();
    return t == Target::Both || (lane == 0 && t == Target::Hrsmc) || (lane == 1 && t == Target::Hrfsmc);
}

void ParameterPanel::setRowVisible(const QString& key, bool visible)
{
    if (ParameterSlider* c = controls_.value(key, nullptr)) c->setVisible(visible);
    if (QLabel* l = labels_.value(key, nullptr)) l->setVisible(visible);
    if (QLabel* b = badges_.value(key, nullptr)) b->setVisible(visible);
}

bool ParameterPanel::eventFilter(QObject* watched, QEvent* event)
{
    // The group's own resize: its width is final then (the panel's comes before its layout's).
    if (watched == surfaces_ && event->type() == QEvent::Resize) placeBadges();
    return QWidget::eventFilter(watched, event);
}

void ParameterPanel::showError(const QString& message)
{
    error_->setText(message);
    error_->setVisible(!message.isEmpty());
}

}  // namespace hsmc::ui
