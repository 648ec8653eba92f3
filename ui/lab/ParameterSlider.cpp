// SPDX-License-Identifier: MIT
#include "ParameterSlider.h"

#include "ClampingSpinBox.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QSlider>

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

namespace {
constexpr int kSteps = 1000;
}  // namespace

ParameterSlider::ParameterSlider(const QString& name, const Range& range, const QString& unit, const QString& tooltip,
                                 QWidget* parent)
    : QWidget(parent), name_(name), range_(range)
{
    setObjectName(QStringLiteral("param_") + name);
    auto* lay = new QHBoxLayout(this);
    lay->setContentsMargins(0, 0, 0, 0);
    lay->setSpacing(6);
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setObjectName(objectName() + QStringLiteral("_slider"));
    slider_->setRange(0, kSteps);
    slider_->setPageStep(kSteps / 20);
    slider_->setMinimumWidth(60);
    auto* spin = new ClampingSpinBox(this);
    spin->onClamp = [this](double typed, double c) {
        emit clamped(name_, typed, c, spin_->minimum(), spin_->maximum());
    };
    spin_ = spin;
    spin_->setObjectName(objectName() + QStringLiteral("_spin"));
    spin_->setDecimals(range.decimals);
    spin_->setRange(range.min, range.max);
    spin_->setSingleStep(range.log ? std::pow(10.0, std::floor(std::log10(std::max(range.min, 1e-12))) + 1)
                                   : (range.max - range.min) / 100.0);
    if (range.log) spin_->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    spin_->setKeyboardTracking(false);  // apply on Enter / focus out, not on every typed digit
    spin_->setAccelerated(true);
    if (!unit.isEmpty()) spin_->setSuffix(QStringLiteral(" ") + unit);
    spin_->setMinimumWidth(88);
    lay->addWidget(slider_, 1);
    lay->addWidget(spin_);
    setToolTip(tooltip);
    slider_->setToolTip(tooltip);
    spin_->setToolTip(tooltip);

    connect(slider_, &QSlider::valueChanged, this, [this](int pos) {
        const double v = fromSlider(pos);
        {
            const QSignalBlocker block(spin_);
            spin_->setValue(v);
        }
        emit edited(name_, spin_->value());
    });
    connect(slider_, &QSlider::sliderReleased, this, [this] { emit released(name_); });
    connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        {
            const QSignalBlocker block(slider_);
            slider_->setValue(toSlider(v));
        }
        emit edited(name_, v);
    });
}

int ParameterSlider::toSlider(double v) const
{
    double f;
    if (range_.log) {
        const double lo = std::max(range_.min, 1e-12);
        f = std::log(std::max(v, lo) / lo) / std::log(range_.max / lo);
    } else {
        f = (v - range_.min) / (range_.max - range_.min);
    }
    return static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * kSteps));
}

double ParameterSlider::fromSlider(int pos) const
{
    const double f = static_cast<double>(pos) / kSteps;
    if (range_.log) {
        const double lo = std::max(range_.min, 1e-12);
        return lo * std::pow(range_.max / lo, f);
    }
    return range_.min + f * (range_.max - range_.min);
}

bool ParameterSlider::isHeld() const
{
    return slider_->isSliderDown();
}

void ParameterSlider::setValue(double v)
{
    if (isHeld()) return;
    if (v == spin_->value() && toSlider(v) == slider_->value()) return;
    const QSignalBlocker b1(slider_);
    const QSignalBlocker b2(spin_);
    // A preset may hold a value outside the slider's span: widen the spin box rather than clamp.
    if (v < spin_->minimum()) spin_->setMinimum(v);
    if (v > spin_->maximum()) spin_->setMaximum(v);
    spin_->setValue(v);
    slider_->setValue(toSlider(v));
}

double ParameterSlider::value() const
{
    return spin_->value();
}

}  // namespace hsmc::ui
