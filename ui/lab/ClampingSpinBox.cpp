// SPDX-License-Identifier: MIT
#include "ClampingSpinBox.h"

#include <QKeyEvent>

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

QValidator::State ClampingSpinBox::validate(QString& input, int& pos) const
{
    const QValidator::State st = QDoubleSpinBox::validate(input, pos);
    if (st == QValidator::Invalid && number(input)) return QValidator::Intermediate;
    return st;
}

void ClampingSpinBox::fixup(QString& input) const
{
    if (const auto v = number(input); v && (*v < minimum() || *v > maximum())) {
        const double c = std::clamp(*v, minimum(), maximum());
        input = textFromValue(c);
        if (onClamp) onClamp(*v, c);
        return;
    }
    QDoubleSpinBox::fixup(input);
}

void ClampingSpinBox::keyPressEvent(QKeyEvent* event)
{
    const int key = event->key();
    if (key == Qt::Key_Escape) {
        setValue(value());  // the held value's text again; nothing is emitted (it did not change)
        clearFocus();
        event->accept();
        return;
    }
    QDoubleSpinBox::keyPressEvent(event);  // Enter: the typed value is taken (valueChanged) first
    if (key == Qt::Key_Return || key == Qt::Key_Enter) clearFocus();
}

std::optional<double> ClampingSpinBox::number(QString text) const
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

}  // namespace hsmc::ui
