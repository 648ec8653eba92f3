// SPDX-License-Identifier: MIT
#include "ParameterSlider.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QSlider>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

namespace hsmc::ui {

namespace {
constexpr int kSteps = 1000;

/// A QDoubleSpinBox that lets an out-of-range number be typed (the stock one refuses the
/// keystroke silently) and, on Enter or focus out, clamps it and reports the clamp.
class ClampingSpinBox : public QDoubleSpinBox {
public:
    using QDoubleSpinBox::QDoubleSpinBox;
    std::function<void(double typed, double clamped)> onClamp;

    QValidator::State validate(QString& input, int& pos) const override
    {
        const QValidator::State st = QDoubleSpinBox::validate(input, pos);
        if (st == QValidator::Invalid && number(input)) return QValidator::Intermediate;
        return st;
    }
    void fixup(QString& input) const override
    {
        if (const auto v = number(input); v && (*v < minimum() || *v > maximum())) {
            const double c = std::clamp(*v, minimum(), maximum());
            input = textFromValue(c);
            if (onClamp) onClamp(*v, c);
            return;
        }
        QDoubleSpinBox::fixup(input);
    }

private:
    [[nodiscard]] std::optional<double> number(QString text) const
    {
        if (!prefix().isEmpty() && text.startsWith(prefix())) text.remove(0, prefix().size());
        if (!suffix().isEmpty() && text.endsWith(suffix())) text.chop(suffix().size());
        text = text.trimmed();
        bool ok = false;
        double v = locale().toDouble(text, &ok);
        if (!ok) v = text.toDouble(&ok);
        if (!ok || !std::isfinite(v)) return std::nullopt;
        return v;
    }
};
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

void ParameterSlider::setValue(double v)
{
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
