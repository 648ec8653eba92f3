// SPDX-License-Identifier: MIT
// Fuzz target: hsmc-cli's option reading (app/cli/RunRequest, OptionValues) — `run` and `bounds`
// read into a checked scenario, never run (a run's length is what the options say; this target
// only reads them). The bytes are the arguments, split on NUL or newline; a first argument
// "bounds" reads the rest as `hsmc-cli bounds`, "run" the rest as `hsmc-cli run`, and anything
// else the whole list as `hsmc-cli run`. --preset VALUE
// reads VALUE itself as the preset's JSON (a ":/presets/…" built-in is loaded as it is): the
// target touches no file.
// Invariants: never crash; exactly one outcome (a request, the help, or a one-sentence refusal);
// an accepted run is a valid scenario within its budget whose selected lane runs --controller,
// with a place to write to; the same arguments give the same scenario; what run accepts can be
// written as a preset and read back unchanged (but for -0.0, which a preset reads as 0: see
// FuzzSupport.h). Each argument also goes through the strict value
// readers, whose results must be what they promise.
#include "FuzzSupport.h"
#include "OptionValues.h"
#include "RunRequest.h"

#include "Preset.h"

#include <QCoreApplication>

#include <cmath>
#include <limits>

namespace {

hsmc::io::PresetResult loadFromArgument(const QString& value)
{
    if (value.startsWith(QStringLiteral(":/"))) return hsmc::io::loadPreset(value);
    return hsmc::io::presetFromJson(value.toUtf8());
}

template <typename Request>
void checkOutcome(const hsmc::app::Parsed<Request>& r)
{
    if (r.request) {
        HSMC_FUZZ_CHECK(r.help.isEmpty() && r.error.isEmpty());
    } else {
        HSMC_FUZZ_CHECK(r.help.isEmpty() != r.error.isEmpty());
    }
}

void checkValueReaders(const QString& text)
{
    using hsmc::app::OptionValues;
    if (auto v = OptionValues::number(text)) HSMC_FUZZ_CHECK(std::isfinite(*v));
    if (auto v = OptionValues::whole(text, -5, 5)) HSMC_FUZZ_CHECK(*v >= -5 && *v <= 5);
    if (auto v = OptionValues::whole(text, 1, std::numeric_limits<long long>::max())) HSMC_FUZZ_CHECK(*v >= 1);
    if (auto v = OptionValues::unsignedWhole(text)) {
        HSMC_FUZZ_CHECK(!text.isEmpty());
        for (const QChar c : text) HSMC_FUZZ_CHECK(c >= u'0' && c <= u'9');
    }
    if (auto v = OptionValues::bytes(text)) HSMC_FUZZ_CHECK(*v >= 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace hsmc;
    fuzz::quietQt();
    // hsmc-cli reads its options with its QCoreApplication in place (main.cpp).
    static int argc = 1;
    static char name[] = "hsmc-cli";
    static char* argv[] = {name, nullptr};
    static QCoreApplication app(argc, argv);

    QStringList args = fuzz::splitArguments(data, size);
    for (const QString& a : args) checkValueReaders(a);

    if (!args.isEmpty() && args.first() == QStringLiteral("bounds")) {
        const auto r = app::parseBounds(args.mid(1), loadFromArgument);
        checkOutcome(r);
        if (r.request) HSMC_FUZZ_CHECK(!r.request->lanes.empty());
        return 0;
    }

    if (!args.isEmpty() && args.first() == QStringLiteral("run")) args.removeFirst();
    const auto r = app::parseRun(args, loadFromArgument);
    checkOutcome(r);
    if (!r.request) return 0;
    const app::RunRequest& q = *r.request;
    HSMC_FUZZ_CHECK(!core::validate(q.scenario));
    HSMC_FUZZ_CHECK(q.lane < q.scenario.lanes.size());
    HSMC_FUZZ_CHECK(QString::fromStdString(q.scenario.lanes[q.lane].controller) == q.controller);
    HSMC_FUZZ_CHECK(!q.csv.isEmpty());  // somewhere to write to: an empty name is bad input (exit 2)
    HSMC_FUZZ_CHECK(!q.budget.check(q.scenario));
    HSMC_FUZZ_CHECK(io::RunBudget::samplesOf(q.scenario) <= static_cast<double>(q.budget.maxSamples));

    const QByteArray json = io::presetToJson({q.scenario, {}, q.events, {}});
    const auto again = app::parseRun(args, loadFromArgument);
    HSMC_FUZZ_CHECK(again.request);
    fuzz::sameText(json, io::presetToJson({again.request->scenario, {}, again.request->events, {}}),
                   "the same arguments read twice give two scenarios");
    const auto reread = io::presetFromJson(json);
    if (!reread.ok()) fuzz::fail(qPrintable("what run accepts is not a valid preset: " + reread.error));
    fuzz::sameText(fuzz::negativeZeroAsZero(json),
                   fuzz::negativeZeroAsZero(io::presetToJson({*reread.scenario, {}, reread.events, {}})),
                   "what run accepts, written as a preset and read back, is another preset");
    return 0;
}
