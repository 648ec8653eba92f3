// SPDX-License-Identifier: MIT
#pragma once
// HSMC_COMPARE_NEAR(actual, expected, tol [, context]): |actual − expected| ≤ tol, and on failure
// a message with both expressions and values, the difference and the tolerance at full precision
// (the hand-written QVERIFY2(std::abs(a - b) < tol, …) lines it replaces each printed something
// different, or nothing), after the optional context (a QString: which row, which lane). NaN on
// either side fails. Use it inside a QtTest slot (it returns on failure).
#include <QString>
#include <QTest>

#include <cmath>
#include <cstdio>

namespace hsmc::test {

// The failure text: "x1: 0.10000000000000001 vs 0.1 (difference 1.3877787807814457e-17 > 1e-18)".
inline bool compareNear(double actual, double expected, double tol, const char* actualText, const char* expectedText,
                        const char* file, int line, const QString& context = {})
{
    const double diff = std::abs(actual - expected);
    if (diff <= tol) return true;  // false for NaN on either side
    char message[512];
    std::snprintf(message, sizeof message, "%s = %.17g, %s = %.17g: difference %.17g > tolerance %.3g", actualText,
                  actual, expectedText, expected, diff, tol);
    const QByteArray text =
        context.isEmpty() ? QByteArray(message) : (context + QStringLiteral(": ")).toUtf8() + message;
    QTest::qFail(text.constData(), file, line);
    return false;
}

}  // namespace hsmc::test

#define HSMC_COMPARE_NEAR(actual, expected, tol, ...)                                              \
    do {                                                                                           \
        if (!::hsmc::test::compareNear(static_cast<double>(actual), static_cast<double>(expected), \
                                       static_cast<double>(tol), #actual, #expected, __FILE__,     \
                                       __LINE__ __VA_OPT__(, ) __VA_ARGS__))                       \
            return;                                                                                \
    } while (false)
