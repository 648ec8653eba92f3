// SPDX-License-Identifier: MIT
// Fuzz target: restoring the lab's session (ui/io/SessionSettings and what the lab reads from it
// at start, ui/lab/LabWindow.cpp and LabDocument.cpp). The bytes are written as the session file
// and read through QSettings, as the lab opens it; when the first byte is odd they are written
// as an old INI session instead and taken over as SessionSettings::open() does.
// Invariants: never crash; every value the lab reads comes back as what it asks for — a boolean,
// a finite number — or as the fallback with a sentence that names the key; the session's
// scenario is a valid scenario or refused with a reason; what was read is written back (sync
// reports success on a writable folder) and reading that and writing it once more changes
// nothing.
#include "FuzzSupport.h"

#include "Preset.h"
#include "SessionSettings.h"

#include <QDir>
#include <QFile>
#include <QSettings>
#include <QTemporaryDir>

#include <cmath>
#include <memory>

namespace {

using hsmc::io::SessionSettings;

// The session files of this process: in memory when the machine has it (a fuzzer writes
// thousands a second). A new name for each file: QSettings caches what it read per file name.
QString nextFile(const char* suffix)
{
    static const QString base =
        QDir(QStringLiteral("/dev/shm")).exists() ? QStringLiteral("/dev/shm") : QDir::tempPath();
    static QTemporaryDir dir(base + QStringLiteral("/hsmc-fuzz-session-XXXXXX"));
    static quint64 counter = 0;
    if (!dir.isValid()) hsmc::fuzz::fail("no temporary folder for the session files");
    return dir.filePath(QStringLiteral("s%1.%2").arg(++counter).arg(QLatin1String(suffix)));
}

bool writeBytes(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size() && f.flush();
}

// A copy of every key of from into a new session file; its name.
QString copySession(const QSettings& from)
{
    const QString path = nextFile("json");
    {
        QSettings to(path, SessionSettings::format());
        for (const QString& key : from.allKeys()) to.setValue(key, from.value(key));
        const QString why = SessionSettings::sync(to);
        if (!why.isEmpty()) hsmc::fuzz::fail("a session that was read could not be written back");
    }
    return path;
}

// What the lab reads at start, read the way it reads it.
void readLikeTheLab(const QSettings& s)
{
    for (const char* key : {"plots/overlay", "plots/presentation", "session/cleanExit"}) {
        for (const bool fallback : {false, true}) {
            QString problem;
            const bool v = SessionSettings::boolValue(s, QLatin1String(key), fallback, &problem);
            if (!problem.isEmpty()) HSMC_FUZZ_CHECK(v == fallback && problem.contains(QLatin1String(key)));
            if (!s.contains(QLatin1String(key))) HSMC_FUZZ_CHECK(v == fallback && problem.isEmpty());
        }
    }
    for (const char* key : {"plots/window", "plots/rate"}) {
        QString problem;
        const double v = SessionSettings::numberValue(s, QLatin1String(key), 1.0, &problem);
        HSMC_FUZZ_CHECK(std::isfinite(v));
        if (!problem.isEmpty()) HSMC_FUZZ_CHECK(v == 1.0 && problem.contains(QLatin1String(key)));
    }
    // The window's geometry and state go to QWidget::restoreGeometry/restoreState, which check
    // the bytes themselves; here only that they read as bytes.
    (void)s.value(QStringLiteral("window/geometry")).toByteArray();
    (void)s.value(QStringLiteral("window/state")).toByteArray();
    for (const char* key : {"session/file", "session/name", "session/description", "session/saved"})
        (void)s.value(QLatin1String(key)).toString();
    if (s.contains(QStringLiteral("session/scenario"))) {
        const auto r = hsmc::io::presetFromJson(s.value(QStringLiteral("session/scenario")).toByteArray());
        if (r.ok())
            HSMC_FUZZ_CHECK(!hsmc::core::validate(*r.scenario));
        else
            HSMC_FUZZ_CHECK(!r.error.isEmpty());
    }
    // Every key, read as each kind the lab may ask for.
    for (const QString& key : s.allKeys()) {
        QString problem;
        HSMC_FUZZ_CHECK(std::isfinite(SessionSettings::numberValue(s, key, 0.0, &problem)));
        (void)SessionSettings::boolValue(s, key, false, &problem);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    hsmc::fuzz::quietQt();
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const bool ini = size > 0 && (data[0] & 1) != 0;
    const QString first = nextFile(ini ? "ini" : "json");
    if (!writeBytes(first, bytes)) hsmc::fuzz::fail("could not write the fuzzed session file");

    std::unique_ptr<QSettings> session;
    QString takenOver;  // the INI case: the session file it is taken over into
    if (ini) {
        // An hsmc-lab 0.1 session, taken over key by key as SessionSettings::open() does.
        const QSettings old(first, QSettings::IniFormat);
        takenOver = nextFile("json");
        session = std::make_unique<QSettings>(takenOver, SessionSettings::format());
        for (const QString& key : old.allKeys()) session->setValue(key, old.value(key));
    } else {
        session = std::make_unique<QSettings>(first, SessionSettings::format());
    }
    readLikeTheLab(*session);

    // Written back and read again: the same keys and values, and once more changes nothing.
    const QString second = copySession(*session);
    const QSettings back(second, SessionSettings::format());
    HSMC_FUZZ_CHECK(back.status() == QSettings::NoError);
    readLikeTheLab(back);
    const QString third = copySession(back);
    const QSettings again(third, SessionSettings::format());
    HSMC_FUZZ_CHECK(again.allKeys() == back.allKeys());
    for (const QString& key : back.allKeys()) HSMC_FUZZ_CHECK(again.value(key) == back.value(key));

    session.reset();  // writes the taken-over session (to be removed with the others)
    for (const QString& f : {first, second, third, takenOver})
        if (!f.isEmpty()) QFile::remove(f);
    return 0;
}
