// SPDX-License-Identifier: MIT
#include "ParameterPanel.h"

#include "sim/TruePlant.h"

#include "ParameterSlider.h"

#include "widgets/LaneLabels.h"

#include "io/TextFormat.h"
#include "sim/PaperCases.h"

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

QString sub(int i)
{
    return io::subscript(i);
}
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

    auto* top = new QFormLayout;
    targetBox_ = new QComboBox(this);
    targetBox_->setObjectName(QStringLiteral("targetBox"));
    targetBox_->addItem(tr("Both controllers"));
    const core::Scenario lanes;  // core's default pair until setScenario names the lanes
    targetBox_->addItem(tr("%1 only").arg(laneName(laneKind(lanes, 0))));
    targetBox_->addItem(tr("%1 only").arg(laneName(laneKind(lanes, 1))));
    targetBox_->setToolTip(
        tr("Which controller an edit applies to. Both (default) keeps the comparison fair: "
           "the two controllers differ only in their switching gain."));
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
    controllers_[0] = s.lanes[0].controller;
    controllers_[1] = s.lanes[1].controller;
    sim_ = s.sim;
    const QString lane[2] = {laneName(laneKind(s, 0)), laneName(laneKind(s, 1))};
    {
        const QSignalBlocker b(targetBox_);
        targetBox_->setItemText(1, tr("%1 only").arg(lane[0]));
        targetBox_->setItemText(2, tr("%1 only").arg(lane[1]));
    }
    controls_.clear();
    badges_.clear();
    badgeRows_.clear();
    badgesBeside_ = true;
    delete body_;
    body_ = new QWidget(this);
    auto* v = new QVBoxLayout(body_);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(4);
    layout_->insertWidget(3, body_);  // below the target selector, the error and the notice lines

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
    const core::SubVec bounds = plant_ ? plant_->slopeBounds() : core::SubVec{};
    const core::PaperCase* paperRow = plant_ ? &core::paperCase(plant_->id()) : nullptr;
    const core::SubVec paperC = paperRow ? paperRow->c : core::SubVec{};

    auto* surfaces = group(tr("Sliding surfaces"), body_);
    for (int i = 0; i < n; ++i) {
        const QString key = QStringLiteral("c%1").arg(i + 1);
        const double hi = std::max({1.5 * bounds[i], 3.0 * paperC[i], 10.0});
        // The symbols are built apart: QString::arg would read "c%10" as placeholder 10.
        const QString ci = QStringLiteral("c") + sub(i + 1), ci0 = ci + sub(0);
        const QString xa = QStringLiteral("x") + sub(2 * i + 1), xb = QStringLiteral("x") + sub(2 * i + 2);
        addSlider(surfaces, key, ci, tr("1/s"), 0.1, hi, 3, true,
                  tr("Slope of the subsystem surface %1 = %2·%3 + %4. On the surface %3 decays like exp(−%2·t): "
                     "a larger %2 is faster but asks for more control. The stability condition (Help ▸ The "
                     "method) needs 0 < %2 < %5 = %6.")
                      .arg(QStringLiteral("s") + sub(i + 1), ci, xa, xb, ci0, io::decimals(bounds[i], 2)));
        // The badge beside its slider, or under it when the dock is too narrow for the whole text
        // ("c₁ < c₁₀ = 66.97 ✓") in the same row (placeBadges): the row below is kept for it.
        auto* badge = new QLabel(surfaces);
        badge->setObjectName(QStringLiteral("badge_") + key);
        badge->setAlignment(Qt::AlignCenter);
        badge->setSizePolicy(QSizePolicy::Maximum, QSizePolicy::Fixed);
        auto* grid = static_cast<QGridLayout*>(surfaces->layout());
        const int row = grid->rowCount() - 1;
        badgeRows_.insert(key, row);
        grid->addWidget(badge, row, 2);
        grid->addItem(new QSpacerItem(0, 0), row + 1, 0);  // keeps the row below free (empty: no height)
        badges_.insert(key, badge);
    }
    surfaces_ = surfaces;
    surfaces->installEventFilter(this);
    for (int i = 0; i + 1 < n; ++i) {
        const QString key = QStringLiteral("lambda%1").arg(i + 1);
        addSlider(surfaces, key, QStringLiteral("λ") + sub(i + 1), QString(), 0.01, 10.0, 3, true,
                  tr("Layer weight of the hierarchy: S%1 = λ%2·S%2 + s%1. It sets how much the lower layer's "
                     "surface counts in the top surface Sₙ that the law drives to zero (non-zero).")
                      .arg(i + 2)
                      .arg(i + 1));
    }
    v->addWidget(surfaces);

    auto* law = group(tr("Reaching law"), body_);
    addSlider(law, QStringLiteral("k"), QStringLiteral("k"), tr("1/s"), 0.0, 20.0, 3, false,
              tr("Reaching gain: the −k·Sₙ term pulls Sₙ to zero exponentially at rate k. Larger k reaches the "
                 "surface sooner, with a larger control effort."));
    addSlider(law, QStringLiteral("eta"), QStringLiteral("η"), QString(), 0.0, 30.0, 3, false,
              tr("%1 switching gain: −η·sgn(Sₙ) gives finite-time reaching and robustness. Larger η: more "
                 "robust, more chattering. %2 replaces it with the fuzzy η(Sₙ).")
                  .arg(lane[0], lane[1]));
    for (int i = 0; i < n; ++i) {
        addSlider(law, QStringLiteral("dbar%1").arg(i + 1), QStringLiteral("d̄") + sub(i + 1), QString(), 0.0, 1.0, 3,
                  false,
                  tr("Assumed bound of the mismatch d%1 on subsystem %1. The law adds −D·m(Sₙ) with "
                     "D = Σ|αᵢ|·d̄ᵢ (the true disturbance amplitude is set below).")
                      .arg(i + 1));
    }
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
               "the paper's %1 figures show.\n"
               "sgn: −D·sgn(Sₙ), Lyapunov-consistent (default). sat: −D·sat(Sₙ/S_scale). "
               "none: dropped, as in the paper's figures.")
                .arg(lane[1]);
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

    auto* fuzzy = group(tr("Fuzzy switching gain (%1)").arg(lane[1]), body_);
    addSlider(fuzzy, QStringLiteral("k1"), QStringLiteral("k₁"), QString(), 0.001, 20.0, 3, true,
              tr("Post-processing gain of the fuzzy block: η(Sₙ) = k₁·Σβⱼyⱼ/Σβⱼ. The paper compares k₁ = 0.01 "
                 "(little chattering, slower) with k₁ = 5 (faster, more chattering)."));
    addSlider(fuzzy, QStringLiteral("s_scale"), QStringLiteral("S_scale"), QString(), 1e-4, 10.0, 4, true,
              tr("Input scaling of the fuzzy block: z = Sₙ / S_scale. A small S_scale saturates the fuzzy input "
                 "early (k₁ = 5 chatters more only around S_scale = 0.001); it is also the boundary layer of the "
                 "sat mismatch term."));
    v->addWidget(fuzzy);
    addBaselineGroups(v);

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
    controllers_[0] = s.lanes[0].controller;
    controllers_[1] = s.lanes[1].controller;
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
            if (auto v = core::getParameter(shownFor(key), key.toStdString())) it.value()->setValue(*v);
        }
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

bool ParameterPanel::eventFilter(QObject* watched, QEvent* event)
{
    // The group's own resize: its width is final then (the panel's comes before its layout's).
    if (watched == surfaces_ && event->type() == QEvent::Resize) placeBadges();
    return QWidget::eventFilter(watched, event);
}

void ParameterPanel::placeBadges()
{
    if (!surfaces_ || badges_.isEmpty()) return;
    auto* grid = static_cast<QGridLayout*>(surfaces_->layout());
    // Beside the slider when label, slider, spin box and the badge's whole text fit the group.
    int need = 0;
    for (auto it = badges_.begin(); it != badges_.end(); ++it) {
        const int row = badgeRows_.value(it.key());
        const QLayoutItem* label = grid->itemAtPosition(row, 0);
        const ParameterSlider* control = controls_.value(it.key(), nullptr);
        if (!label || !control) continue;
        need = std::max(need, label->sizeHint().width() + control->minimumSizeHint().width() +
                                  it.value()->sizeHint().width() + 2 * grid->horizontalSpacing());
    }
    const QMargins m = grid->contentsMargins();
    const bool beside = surfaces_->contentsRect().width() - m.left() - m.right() >= need;
    if (beside == badgesBeside_) return;
    badgesBeside_ = beside;
    for (auto it = badges_.begin(); it != badges_.end(); ++it) {
        const int row = badgeRows_.value(it.key());
        grid->removeWidget(it.value());
        if (beside)
            grid->addWidget(it.value(), row, 2);
        else
            grid->addWidget(it.value(), row + 1, 1, 1, 2, Qt::AlignLeft | Qt::AlignTop);
    }
}

QString ParameterPanel::badgeText(int i, double c, double bound)
{
    // Built from parts: QString::arg would read "c%10" as placeholder 10. Two decimals, as the
    // bounds are quoted (66.97, 294.30); a symbol besides the colour, for colour-blind viewers.
    const QString ci = QStringLiteral("c") + io::subscript(i), ci0 = ci + io::subscript(0);
    if (!(c > 0.0)) return QStringLiteral("%1 ≤ 0 ✗").arg(ci);
    const bool ok = c < bound;
    return QStringLiteral("%1 %2 %3 = %4 %5")
        .arg(ci, ok ? QStringLiteral("<") : QStringLiteral("≥"), ci0, io::decimals(bound, 2),
             ok ? QStringLiteral("✓") : QStringLiteral("✗"));
}

void ParameterPanel::updateBadges()
{
    if (!plant_) return;
    const core::SubVec bounds = plant_->slopeBounds();
    for (auto it = badges_.begin(); it != badges_.end(); ++it) {
        const int i = it.key().mid(1).toInt() - 1;
        // What the slope's control shows: the user's value at once, the applied one after the report.
        const ParameterSlider* control = controls_.value(it.key(), nullptr);
        const double c = control ? control->value() : shown().c[i];
        const bool ok = c > 0.0 && c < bounds[i];
        const QString ci = QStringLiteral("c") + sub(i + 1);
        QLabel* b = it.value();
        const QString real = trueBounds_ ? tr(" · true %1").arg(io::decimals((*trueBounds_)[i], 2)) : QString();
        b->setText(badgeText(i + 1, c, bounds[i]) + real);
        b->setToolTip(tr("%1 = %2, bound %3 = %4 (the stability condition, Help ▸ The method): %5")
                          .arg(ci, QString::number(c, 'g', 4), ci + sub(0), io::decimals(bounds[i], 2),
                               ok ? tr("within the bound") : tr("outside the bound — stability is not guaranteed")) +
                      (trueBounds_ ? tr("\nThe true plant's bound, from its parameters: %1 (the controllers design "
                                        "against the model's).")
                                         .arg(io::decimals((*trueBounds_)[i], 2))
                                   : QString()));
        b->setProperty("within", ok);
        b->setStyleSheet(ok ? QStringLiteral("QLabel { color: #1b5e20; background: #e3f2e5; border-radius: 3px;"
                                             " padding: 1px 4px; }")
                            : QStringLiteral("QLabel { color: #b00020; background: #fde7ea; border-radius: 3px;"
                                             " padding: 1px 4px; font-weight: bold; }"));
    }
    placeBadges();  // a longer text may no longer fit beside its slider
}

void ParameterPanel::showError(const QString& message)
{
    error_->setText(message);
    error_->setVisible(!message.isEmpty());
}

}  // namespace hsmc::ui
