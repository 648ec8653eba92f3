// SPDX-License-Identifier: MIT
#pragma once
// ParameterSlider: one tunable as a labelled slider + spin box pair (linear or logarithmic
// slider, the spin box shows the unit). GUI thread only. setValue() never emits; a user edit of
// either control moves the other and emits edited() once. A typed value outside the range is
// not swallowed: it is clamped to the nearest end, and clamped() says so before edited().
// setValue() leaves a control the user holds alone: not while the slider is dragged, and a value
// equal to the shown one does not rewrite the spin box (text being typed there survives).
#include <QString>
#include <QWidget>

class QDoubleSpinBox;
class QSlider;

namespace hsmc::ui {

class ParameterSlider : public QWidget {
    Q_OBJECT
public:
    struct Range {
        double min = 0.0, max = 1.0;
        int decimals = 3;
        bool log = false;  ///< logarithmic slider (min > 0)
    };
    /// name: the parameter's key (objectName "param_<name>", children "…_slider", "…_spin").
    ParameterSlider(const QString& name, const Range& range, const QString& unit, const QString& tooltip,
                    QWidget* parent = nullptr);

    void setValue(double v);  ///< no signal; ignored while the user drags the slider
    /// True while the user drags the slider.
    [[nodiscard]] bool isHeld() const;
    [[nodiscard]] double value() const;
    [[nodiscard]] QString name() const { return name_; }
    [[nodiscard]] QSlider* slider() const { return slider_; }
    [[nodiscard]] QDoubleSpinBox* spinBox() const { return spin_; }

signals:
    void edited(const QString& name, double value);
    /// The user typed `typed`, outside [min, max]; the control took `clamped` instead.
    void clamped(const QString& name, double typed, double clamped, double min, double max);
    /// The user let go of the slider.
    void released(const QString& name);

private:
    [[nodiscard]] int toSlider(double v) const;
    [[nodiscard]] double fromSlider(int pos) const;

    QString name_;
    Range range_;
    QSlider* slider_;
    QDoubleSpinBox* spin_;
};

}  // namespace hsmc::ui
