// SPDX-License-Identifier: MIT
#include "TruePlantPanel.h"

#include "QtText.h"

#include "ParameterSlider.h"

#include "io/TextFormat.h"

#include <QAction>
#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace hsmc::ui {

namespace {
// The delays a class tries (up to 0.1 s at 1 kHz); the core takes up to kMaxDelaySamples.
constexpr int kMaxDelayInPanel = 100;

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

using io::qs;

bool isCart(const core::Plant& plant, int i)
{
    return plant.stateUnit(2 * i) == "m";
}

QLabel* note(const QString& text, QWidget* parent)
{
    auto* l = new QLabel(text, parent);
    l->setWordWrap(true);
    l->setStyleSheet(QStringLiteral("QLabel { color: #555; }"));
    return l;
}
}  // namespace

TruePlantPanel::TruePlantPanel(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("truePlantPanel"));
    layout_ = new QVBoxLayout(this);
    layout_->setContentsMargins(4, 4, 4, 4);
    switch_ = new QToolButton(this);
    switch_->setObjectName(QStringLiteral("realisticButton"));
    switch_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    switch_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    switch_->hide();
    layout_->addWidget(switch_);
    summary_ = new QLabel(this);
    summary_->setObjectName(QStringLiteral("truePlantSummary"));
    summary_->setWordWrap(true);
    summary_->setTextFormat(Qt::PlainText);
    layout_->addWidget(summary_);
    notice_ = new QLabel(this);
    notice_->setObjectName(QStringLiteral("truePlantClamped"));
    notice_->setWordWrap(true);
    notice_->setStyleSheet(QStringLiteral("QLabel { color: #6d4c00; background: #fff4d6; padding: 2px; }"));
    notice_->hide();
    layout_->addWidget(notice_);
    noticeTimer_ = new QTimer(this);
    noticeTimer_->setSingleShot(true);
    noticeTimer_->setInterval(10000);
    connect(noticeTimer_, &QTimer::timeout, notice_, &QWidget::hide);
    layout_->addWidget(
        note(tr("Both controllers compute with the model; the simulation advances this plant, the same for "
                "both. Every change takes effect at once, from the current sample on, except the delays: "
                "they take effect at the next reset (R)."),
             this));
}

void TruePlantPanel::setSwitch(QAction* realistic)
{
    switch_->setDefaultAction(realistic);
    switch_->show();
}

ParameterSlider* TruePlantPanel::addSlider(QWidget* box, const QString& key, const QString& label, const QString& unit,
                                           double min, double max, int decimals, bool log, const QString& tooltip)
{
    auto* grid = static_cast<QGridLayout*>(box->layout());
    const int row = grid->rowCount();
    auto* l = new QLabel(label, box);
    l->setToolTip(tooltip);
    auto* s = new ParameterSlider(QStringLiteral("true_") + key, {min, max, decimals, log}, unit, tooltip, box);
    grid->addWidget(l, row, 0);
    grid->addWidget(s, row, 1);
    controls_.insert(key, s);
    connect(s, &ParameterSlider::edited, this, [this, key](const QString&, double v) { edit(key, v); });
    // A typed value outside the control's range is clamped, and the panel says so.
    connect(s, &ParameterSlider::clamped, this,
            [this, label, unit](const QString&, double typed, double to, double lo, double hi) {
                const QString u = unit.isEmpty() ? QString() : QStringLiteral(" ") + unit;
                notice_->setText(tr("%1: %2%5 is outside %3 … %4%5 — clamped to %6%5.")
                                     .arg(label)
                                     .arg(typed, 0, 'g', 6)
                                     .arg(lo, 0, 'g', 6)
                                     .arg(hi, 0, 'g', 6)
                                     .arg(u)
                                     .arg(to, 0, 'g', 6));
                notice_->show();
            });
    connect(s, &ParameterSlider::released, this, [this, key] {
        emit sliderReleased(key);
        showControls();
    });
    return s;
}

void TruePlantPanel::setPlant(std::shared_ptr<const core::Plant> plant, const core::TruePlant& truth)
{
    plant_ = std::move(plant);
    truth_ = active_ = truth;
    controls_.clear();
    delete body_;
    body_ = new QWidget(this);
    auto* v = new QVBoxLayout(body_);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(4);
    layout_->addWidget(body_);
    if (!plant_) return;
    const int n = plant_->subsystems();

    auto* errors = group(tr("Parameter errors (plant vs. model)"), body_);
    for (const core::PlantParameter& p : plant_->parameters()) {
        const QString name = QString::fromStdString(p.name);
        addSlider(errors, QStringLiteral("err.") + name, qs(p.symbol), QStringLiteral("%"), -50.0, 50.0, 1, false,
                  tr("How far the plant's %1 is from the model's %2 %3: the plant has %2·(1 + error). The "
                     "controllers keep the model's value. %4")
                      .arg(qs(p.symbol), QString::number(p.value, 'g', 4), QString::fromStdString(p.unit),
                           QString::fromStdString(p.description)));
    }
    v->addWidget(errors);

    auto* friction = group(tr("Friction b·v + F·tanh(v/vₛ)"), body_);
    for (int i = 0; i < n; ++i) {
        const bool cart = isCart(*plant_, i);
        const QString where = qs(plant_->jointKey(i));
        const QString s = io::subscript(i + 1);
        addSlider(friction, QStringLiteral("fric.v%1").arg(i + 1), QStringLiteral("b") + s,
                  cart ? tr("N·s/m") : tr("N·m·s/rad"), 0.0, cart ? 5.0 : 0.05, cart ? 3 : 4, false,
                  tr("Viscous friction at %1: a force −b·v against its velocity.").arg(where));
        addSlider(friction, QStringLiteral("fric.c%1").arg(i + 1), QStringLiteral("F") + s, cart ? tr("N") : tr("N·m"),
                  0.0, cart ? 5.0 : 0.1, cart ? 3 : 4, false,
                  tr("Coulomb friction at %1: −F·tanh(v/vₛ), smooth so the integrator meets no jump (vₛ = %2).")
                      .arg(where, QString::number(truth.friction.smoothing, 'g', 3)));
    }
    v->addWidget(friction);

    const QString inputUnit = qs(plant_->inputUnit());
    auto* actuator = group(tr("Actuator"), body_);
    addSlider(actuator, QStringLiteral("u_max"), QStringLiteral("u_max"), inputUnit, 0.0,
              10.0 * plant_->referenceKick(plant_->drivenCoordinate()), 2, false,
              tr("The plant receives u limited to ±u_max (0: no limit). The law does not know: past the limit "
                 "the reaching argument no longer holds."));
    addSlider(actuator, QStringLiteral("lag"), QStringLiteral("τ"), tr("ms"), 0.0, 50.0, 2, false,
              tr("First-order actuator lag τ·u̇ₐ = u − uₐ (0: none): the input the plant gets follows the "
                 "command with a time constant τ."));
    {
        auto* grid = static_cast<QGridLayout*>(actuator->layout());
        auto spin = [&](QSpinBox*& box, const QString& name, const QString& label, const QString& tip) {
            const int row = grid->rowCount();
            auto* l = new QLabel(label, actuator);
            box = new QSpinBox(actuator);
            box->setObjectName(name);
            box->setRange(0, kMaxDelayInPanel);
            box->setSuffix(tr(" × Ts"));  // whole samples
            box->setKeyboardTracking(false);
            box->setToolTip(tip);
            l->setToolTip(tip);
            grid->addWidget(l, row, 0);
            grid->addWidget(box, row, 1);
        };
        spin(actuationDelay_, QStringLiteral("actuationDelayBox"), tr("Input delay"),
             tr("The plant receives the controller's u this many samples late. Takes effect at the next reset."));
        spin(measurementDelay_, QStringLiteral("measurementDelayBox"), tr("Sensor delay"),
             tr("The controller sees the state this many samples late. Takes effect at the next reset."));
        connect(actuationDelay_, &QSpinBox::valueChanged, this,
                [this](int k) { edit(QStringLiteral("actuation_delay"), k); });
        connect(measurementDelay_, &QSpinBox::valueChanged, this,
                [this](int k) { edit(QStringLiteral("measurement_delay"), k); });
        pending_ = new QLabel(actuator);
        pending_->setObjectName(QStringLiteral("delayPending"));
        pending_->setWordWrap(true);
        pending_->setStyleSheet(QStringLiteral("QLabel { color: #6d4c00; background: #fff4d6; padding: 2px; }"));
        pending_->hide();
        grid->addWidget(pending_, grid->rowCount(), 0, 1, 2);
    }
    v->addWidget(actuator);

    auto* sensing = group(tr("What the controller sees"), body_);
    {
        auto* grid = static_cast<QGridLayout*>(sensing->layout());
        measurement_ = new QComboBox(sensing);
        measurement_->setObjectName(QStringLiteral("measurementBox"));
        measurement_->addItem(tr("the exact state"));
        measurement_->addItem(tr("the state + Gaussian noise"));
        measurement_->addItem(tr("encoder counts, rates by differencing"));
        measurement_->setToolTip(
            tr("Noise: σ per state entry, one draw per sample, the same for both controllers "
               "(seeded from the run's seed). Encoders: positions rounded to counts, rates "
               "from the difference of two readings over Ts."));
        grid->addWidget(measurement_, 0, 0, 1, 2);
        connect(measurement_, &QComboBox::activated, this, [this](int i) { edit(QStringLiteral("measurement"), i); });
    }
    noiseBox_ = group(tr("Noise σ"), sensing);
    for (int j = 0; j < plant_->states(); ++j) {
        const QString unit = QString::fromStdString(plant_->stateUnit(j));
        addSlider(noiseBox_, QStringLiteral("sigma%1").arg(j + 1), QStringLiteral("x") + io::subscript(j + 1), unit,
                  0.0, j % 2 == 0 ? 0.01 : 0.1, 5, false,
                  tr("Standard deviation of the noise on x%1 (%2).").arg(j + 1).arg(unit));
    }
    static_cast<QGridLayout*>(sensing->layout())->addWidget(noiseBox_, 1, 0, 1, 2);
    encoderBox_ = group(tr("Encoders"), sensing);
    addSlider(encoderBox_, QStringLiteral("counts_per_rev"), tr("counts/rev"), QString(), 64.0, 1.0e6, 0, true,
              tr("Encoder counts per revolution on the joints: the angle's resolution is 2π / counts."));
    bool cartInPlant = false;
    for (int i = 0; i < n; ++i) cartInPlant = cartInPlant || isCart(*plant_, i);
    if (cartInPlant)
        addSlider(encoderBox_, QStringLiteral("counts_per_metre"), tr("counts/m"), QString(), 100.0, 1.0e7, 0, true,
                  tr("Encoder counts per metre on the cart."));
    static_cast<QGridLayout*>(sensing->layout())->addWidget(encoderBox_, 2, 0, 1, 2);
    v->addWidget(sensing);
    v->addStretch(1);
    showControls();
}

void TruePlantPanel::showTruePlant(const core::TruePlant& truth)
{
    truth_ = truth;
    showControls();
}

void TruePlantPanel::resetTaken(const core::TruePlant& truth)
{
    active_ = truth;
    showTruePlant(truth);
}

QString TruePlantPanel::pendingNote() const
{
    return pending_ && !pending_->isHidden() ? pending_->text() : QString();
}

void TruePlantPanel::updatePending()
{
    if (!pending_) return;
    const bool waits =
        truth_.actuationDelay != active_.actuationDelay || truth_.measurementDelay != active_.measurementDelay;
    pending_->setText(tr("The run still has an input delay of %1 and a sensor delay of %2 samples: the new "
                         "delays take effect at the next reset (R).")
                          .arg(active_.actuationDelay)
                          .arg(active_.measurementDelay));
    pending_->setVisible(waits);
}

void TruePlantPanel::showControls()
{
    if (!plant_) return;
    for (auto it = controls_.begin(); it != controls_.end(); ++it) {
        const QString& key = it.key();
        double v = 0.0;
        if (key.startsWith(QStringLiteral("err."))) {
            const auto e = truth_.error.find(key.mid(4).toStdString());
            v = e == truth_.error.end() ? 0.0 : 100.0 * e->second;
        } else if (key.startsWith(QStringLiteral("fric."))) {
            const int i = key.mid(6).toInt() - 1;
            v = key[5] == QLatin1Char('v') ? truth_.friction.viscous[i] : truth_.friction.coulomb[i];
        } else if (key.startsWith(QStringLiteral("sigma"))) {
            v = truth_.noiseSigma[key.mid(5).toInt() - 1];
        } else if (key == QStringLiteral("u_max")) {
            v = truth_.uMax;
        } else if (key == QStringLiteral("lag")) {
            v = truth_.lag * 1e3;
        } else if (key == QStringLiteral("counts_per_rev")) {
            v = truth_.countsPerRev;
        } else if (key == QStringLiteral("counts_per_metre")) {
            v = truth_.countsPerMetre;
        }
        it.value()->setValue(v);
    }
    for (QSpinBox* b : {actuationDelay_, measurementDelay_}) {
        const QSignalBlocker block(b);
        b->setValue(b == actuationDelay_ ? truth_.actuationDelay : truth_.measurementDelay);
    }
    {
        const QSignalBlocker block(measurement_);
        measurement_->setCurrentIndex(static_cast<int>(truth_.measurement));
    }
    noiseBox_->setVisible(truth_.measurement == core::Measurement::Noise);
    encoderBox_->setVisible(truth_.measurement == core::Measurement::Quantised);
    summary_->setText(
        truth_.ideal()
            ? tr("Ideal: the plant is exactly the controllers' model.")
            : tr("⚙ Real plant, not the model: %1.").arg(QString::fromStdString(core::describe(truth_, *plant_))));
    summary_->setStyleSheet(truth_.ideal() ? QStringLiteral("QLabel { padding: 3px; }")
                                           : QStringLiteral("QLabel { color: #4a3300; background: #fff4d6; border: "
                                                            "1px solid #e0c070; border-radius: 3px; padding: 3px; }"));
    updatePending();
}

void TruePlantPanel::edit(const QString& key, double value)
{
    if (!plant_) return;
    core::TruePlant t = truth_;
    QString text;
    const QString number = QString::number(value, 'g', 4);
    if (key.startsWith(QStringLiteral("err."))) {
        t.error[key.mid(4).toStdString()] = value / 100.0;
        text = tr("%1 error = %2%3 %").arg(key.mid(4), value > 0 ? QStringLiteral("+") : QString(), number);
    } else if (key.startsWith(QStringLiteral("fric."))) {
        const int i = key.mid(6).toInt() - 1;
        (key[5] == QLatin1Char('v') ? t.friction.viscous : t.friction.coulomb)[i] = value;
        text = tr("%1 friction at %2 = %3")
                   .arg(key[5] == QLatin1Char('v') ? tr("viscous") : tr("Coulomb"), qs(plant_->jointKey(i)), number);
    } else if (key.startsWith(QStringLiteral("sigma"))) {
        t.noiseSigma[key.mid(5).toInt() - 1] = value;
        text = tr("noise σ of x%1 = %2").arg(key.mid(5), number);
    } else if (key == QStringLiteral("u_max")) {
        t.uMax = value;
        text = value > 0 ? tr("u_max = %1 %2").arg(number, qs(plant_->inputUnit())) : tr("no input limit");
    } else if (key == QStringLiteral("lag")) {
        t.lag = value * 1e-3;
        text = tr("lag τ = %1 ms").arg(number);
    } else if (key == QStringLiteral("counts_per_rev")) {
        t.countsPerRev = value;
        text = tr("%1 counts/rev").arg(number);
    } else if (key == QStringLiteral("counts_per_metre")) {
        t.countsPerMetre = value;
        text = tr("%1 counts/m").arg(number);
    } else if (key == QStringLiteral("actuation_delay")) {
        t.actuationDelay = static_cast<int>(value);
        text = tr("input delay %1 samples (from the next reset)").arg(t.actuationDelay);
    } else if (key == QStringLiteral("measurement_delay")) {
        t.measurementDelay = static_cast<int>(value);
        text = tr("sensor delay %1 samples (from the next reset)").arg(t.measurementDelay);
    } else if (key == QStringLiteral("measurement")) {
        t.measurement = static_cast<core::Measurement>(std::clamp(static_cast<int>(value), 0, 2));
        text = measurement_->itemText(static_cast<int>(t.measurement));
    }
    emit truePlantEdited(t, key, text);
}

}  // namespace hsmc::ui
