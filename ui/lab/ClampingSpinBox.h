// SPDX-License-Identifier: MIT
#pragma once
// ClampingSpinBox: a QDoubleSpinBox that lets an out-of-range number be typed (the stock one
// refuses the keystroke silently) and, on Enter or focus out, clamps it to the nearest end and
// reports the clamp through onClamp, so the user is told rather than ignored. Enter (after the
// value is taken) and Escape (the typed text dropped, the value shown again) hand the keyboard
// back to the window, so its one-key shortcuts (Space, R, …) work again. GUI thread only.
#include <QDoubleSpinBox>

#include <functional>
#include <optional>

namespace hsmc::ui {

class ClampingSpinBox : public QDoubleSpinBox {
    Q_OBJECT
public:
    using QDoubleSpinBox::QDoubleSpinBox;

    /// Called with the typed number and the value the box took instead.
    std::function<void(double typed, double clamped)> onClamp;

    QValidator::State validate(QString& input, int& pos) const override;
    void fixup(QString& input) const override;

protected:
    void keyPressEvent(QKeyEvent* event) override;

private:
    /// The number in text (prefix and suffix stripped; the locale's or C's decimal point).
    [[nodiscard]] std::optional<double> number(QString text) const;
};

}  // namespace hsmc::ui
