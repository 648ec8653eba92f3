// SPDX-License-Identifier: MIT
// Fuzz target: File ▸ Open preset from CSV — the preset read back from the comment block of a
// trace CSV (ui/io/TraceExport: presetFromCsvText, and presetFromCsvComments on a file, which
// reads only the comment block, bounded).
// Invariants: never crash; a refusal has a reason; an accepted preset is a valid scenario; the
// file reader and the text reader agree on every input (the bounded read stops where the text
// reader stops); and the lab's own export of the accepted preset (traceCsv) reads back to the
// same preset.
#include "FuzzSupport.h"

#include "Preset.h"
#include "TraceExport.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

namespace {

QString scratchFile()
{
    static const QString base =
        QDir(QStringLiteral("/dev/shm")).exists() ? QStringLiteral("/dev/shm") : QDir::tempPath();
    static QTemporaryDir dir(base + QStringLiteral("/hsmc-fuzz-csv-XXXXXX"));
    if (!dir.isValid()) hsmc::fuzz::fail("no temporary folder for the CSV file");
    return dir.filePath(QStringLiteral("trace.csv"));
}

QByteArray jsonOf(const hsmc::io::PresetResult& r, bool withEvents)
{
    return hsmc::io::presetToJson({*r.scenario, r.info, withEvents ? r.events : hsmc::core::EventLog{}, {}});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace hsmc;
    fuzz::quietQt();
    const QByteArray csv(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const io::PresetResult r = io::presetFromCsvText(csv);
    if (r.ok())
        HSMC_FUZZ_CHECK(!core::validate(*r.scenario));
    else
        HSMC_FUZZ_CHECK(!r.error.isEmpty());

    // The same bytes as a file, as the menu command reads them.
    const QString path = scratchFile();
    {
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(csv) != csv.size() || !f.flush())
            fuzz::fail("could not write the fuzzed CSV file");
    }
    const io::PresetResult fromFile = io::presetFromCsvComments(path);
    HSMC_FUZZ_CHECK(fromFile.ok() == r.ok());
    if (r.ok())
        HSMC_FUZZ_CHECK(jsonOf(fromFile, true) == jsonOf(r, true));
    else
        HSMC_FUZZ_CHECK(fromFile.error == r.error);
    if (!r.ok()) return 0;

    // The lab's export of this preset (no rows) gives the preset back.
    QString error;
    const QByteArray exported = io::traceCsv(*r.scenario, {}, {}, &error, r.info);
    HSMC_FUZZ_CHECK(!exported.isEmpty() && error.isEmpty());
    const io::PresetResult back = io::presetFromCsvText(exported);
    HSMC_FUZZ_CHECK(back.ok() && jsonOf(back, false) == jsonOf(r, false));
    return 0;
}
