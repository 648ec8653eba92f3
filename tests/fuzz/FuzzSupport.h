// SPDX-License-Identifier: MIT
#pragma once
// What the fuzz targets share: a check that traps (libFuzzer records the input), Qt's warnings
// kept quiet (a target sees millions of bad inputs; a warning per input is noise), and the
// fuzzed bytes as a command line.
#include <QByteArray>
#include <QRegularExpression>
#include <QString>
#include <QStringList>
#include <QtGlobal>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace hsmc::fuzz {

/// A violated invariant: say which, then abort so libFuzzer (or the ctest replay) records it.
[[noreturn]] inline void fail(const char* what)
{
    std::fprintf(stderr, "fuzz invariant violated: %s\n", what);
    std::abort();
}
#define HSMC_FUZZ_CHECK(cond)                   \
    do {                                        \
        if (!(cond)) ::hsmc::fuzz::fail(#cond); \
    } while (false)

/// A violated invariant "the same text twice": prints both texts, then fails.
inline void sameText(const QByteArray& first, const QByteArray& second, const char* what)
{
    if (first == second) return;
    std::fprintf(stderr, "--- first:\n%s\n--- second:\n%s\n", first.constData(), second.constData());
    fail(what);
}

/// Preset JSON with each number token -0.0 written as 0: the one double a preset does not carry
/// bit for bit (Qt's JSON reader keeps an integral number as an integer, so "-0.0" reads as +0;
/// the README and tests/io/tst_preset.cpp negativeZeroLoadsAsZero say so). Applied to both sides
/// of a comparison.
inline QByteArray negativeZeroAsZero(const QByteArray& json)
{
    static const QRegularExpression token(QStringLiteral("(?<![0-9.eE])-0\\.0(?![0-9eE])"));
    return QString::fromUtf8(json).replace(token, QStringLiteral("0")).toUtf8();
}

/// Qt's debug and warning messages dropped; a fatal one still aborts.
inline void quietQt()
{
    static const bool installed = [] {
        qInstallMessageHandler([](QtMsgType type, const QMessageLogContext&, const QString& msg) {
            if (type == QtFatalMsg) {
                std::fprintf(stderr, "qFatal: %s\n", qUtf8Printable(msg));
                std::abort();
            }
        });
        return true;
    }();
    (void)installed;
}

/// The bytes as arguments: split on NUL or newline (each piece UTF-8, as a terminal would pass
/// it; an empty piece is an empty argument, as '' on a shell command line).
inline QStringList splitArguments(const std::uint8_t* data, std::size_t size)
{
    QStringList args;
    QByteArray piece;
    for (std::size_t i = 0; i < size; ++i) {
        const char c = static_cast<char>(data[i]);
        if (c == '\0' || c == '\n') {
            args << QString::fromUtf8(piece);
            piece.clear();
        } else {
            piece += c;
        }
    }
    if (!piece.isEmpty()) args << QString::fromUtf8(piece);
    return args;
}

}  // namespace hsmc::fuzz
