// SPDX-License-Identifier: MIT
#pragma once
// Numbers as text in the Qt layer: the one place a number becomes a QString for a message, a
// label or a file. Built on core::num (core/model/Format.h), so the GUI, the CLI and the files
// write the same digits.
#include "model/Format.h"

#include <QString>

#include <cmath>

namespace hsmc::io {

/// Shortest text that reads back to the same double ("0.1", "1e-05", "nan").
[[nodiscard]] inline QString num(double v)
{
    return QString::fromStdString(core::num(v));
}
[[nodiscard]] inline QString num(int v)
{
    return QString::number(v);
}

/// v with exactly `places` decimals, for people ("66.97", "294.30"); "n/a" for NaN.
[[nodiscard]] inline QString decimals(double v, int places)
{
    return std::isnan(v) ? QStringLiteral("n/a") : QString::number(v, 'f', places);
}

/// Unicode subscript digits of i ≥ 0: 1 → "₁", 10 → "₁₀" (for c₁₀, x₁, s₂).
[[nodiscard]] inline QString subscript(int i)
{
    static const QString digits = QStringLiteral("₀₁₂₃₄₅₆₇₈₉");
    const QString plain = QString::number(i < 0 ? -i : i);
    QString out;
    for (const QChar ch : plain) out += digits[ch.digitValue()];
    return out;
}

}  // namespace hsmc::io
