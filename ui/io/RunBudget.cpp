// SPDX-License-Identifier: MIT
#include "RunBudget.h"

#include "model/Format.h"

#include <cmath>

namespace hsmc::io {

RunBudget RunBudget::cliTrace()
{
    RunBudget b;
    b.maxSamples = kCliSamples;
    b.maxBytes = kCliBytes;
    b.samplesHint = QStringLiteral("raise it with --max-samples N");
    b.bytesHint = QStringLiteral("raise it with --max-bytes N");
    return b;
}

RunBudget RunBudget::dashboardExport()
{
    RunBudget b;
    b.maxSamples = kExportSamples;
    b.maxBytes = 0;
    b.samplesHint = QStringLiteral("shorten --duration or lengthen the preset's simulation.ts");
    return b;
}

double RunBudget::samplesOf(const core::Scenario& s)
{
    return std::round(s.duration / s.sim.ts) + 1.0;
}

std::optional<QString> RunBudget::check(const core::Scenario& s, int bytesPerRowAtLeast) const
{
    const double rows = samplesOf(s);
    const auto num = [](double v) { return QString::fromStdString(core::num(v)); };
    if (!(rows <= static_cast<double>(maxSamples)))
        return QStringLiteral(
                   "the run is %1 samples per controller (duration %2 s / Ts %3 s + 1), more than the budget of "
                   "%4 samples%5")
            .arg(num(rows), num(s.duration), num(s.sim.ts), QString::number(maxSamples),
                 samplesHint.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(samplesHint));
    if (maxBytes > 0 && bytesPerRowAtLeast > 0 && rows * bytesPerRowAtLeast > static_cast<double>(maxBytes))
        return QStringLiteral(
                   "the trace would be at least %1 bytes (%2 rows of at least %3 bytes), more than the budget of "
                   "%4 bytes%5")
            .arg(num(rows * bytesPerRowAtLeast), num(rows), QString::number(bytesPerRowAtLeast),
                 QString::number(maxBytes), bytesHint.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(bytesHint));
    return std::nullopt;
}

}  // namespace hsmc::io
