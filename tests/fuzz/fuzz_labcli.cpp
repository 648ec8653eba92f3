// SPDX-License-Identifier: MIT
// Fuzz target: hsmc-lab's command line (app/lab/LabCommandLine), read as main() reads it: before
// any application object exists — no QApplication, no QCoreApplication, no display. The bytes are
// the arguments after the program name, split on NUL or newline.
// Invariants: never crash; exactly one outcome — options to go on with (exit code 0, nothing to
// print), a text for standard output (--help, --version; exit 0), or a refusal (exit 2, one
// "hsmc-lab: …" message on standard error); every accepted option is within its stated range.
#include "FuzzSupport.h"
#include "LabCommandLine.h"

#include "plants/Plant.h"

#include <cmath>
#include <string>

using hsmc::app::LabCommandLine;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    hsmc::fuzz::quietQt();
    const QStringList args = QStringList{QStringLiteral("hsmc-lab")} + hsmc::fuzz::splitArguments(data, size);
    const LabCommandLine r = LabCommandLine::parse(args);
    if (!r.options) {
        if (r.exitCode == 0) {
            HSMC_FUZZ_CHECK(!r.out.isEmpty() && r.err.isEmpty());
        } else {
            HSMC_FUZZ_CHECK(r.exitCode == 2);
            HSMC_FUZZ_CHECK(r.out.isEmpty() && r.err.startsWith(QStringLiteral("hsmc-lab: ")) && r.err.endsWith('\n'));
        }
        return 0;
    }
    HSMC_FUZZ_CHECK(r.exitCode == 0 && r.out.isEmpty() && r.err.isEmpty());
    const LabCommandLine::Options& o = *r.options;
    HSMC_FUZZ_CHECK(o.presetPath.isEmpty() || o.plant.isEmpty());  // a preset names its plant
    if (!o.plant.isEmpty()) {
        bool known = false;
        for (const std::string& id : hsmc::core::plantIds()) known = known || o.plant == QString::fromStdString(id);
        HSMC_FUZZ_CHECK(known);
    }
    if (o.rate) HSMC_FUZZ_CHECK(*o.rate == 0.0 || (*o.rate >= 0.1 && *o.rate <= 10.0));
    if (o.exportTo) {
        const LabCommandLine::Export& e = *o.exportTo;
        HSMC_FUZZ_CHECK(!e.path.isEmpty());
        HSMC_FUZZ_CHECK(e.width >= 200 && e.width <= 20000 && e.height >= 150 && e.height <= 20000);
        HSMC_FUZZ_CHECK(e.dpi >= 30 && e.dpi <= 1200);
        if (e.duration) HSMC_FUZZ_CHECK(std::isfinite(*e.duration) && *e.duration > 0.0 && *e.duration <= 3600.0);
    }
    // The same arguments read again give the same outcome (nothing in the parse is remembered).
    const LabCommandLine again = LabCommandLine::parse(args);
    HSMC_FUZZ_CHECK(again.options && again.options->presetPath == o.presetPath && again.options->plant == o.plant &&
                    again.options->run == o.run && again.options->rate == o.rate &&
                    again.options->exportTo.has_value() == o.exportTo.has_value());
    return 0;
}
