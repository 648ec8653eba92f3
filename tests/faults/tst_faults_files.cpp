// SPDX-License-Identifier: MIT
// The `faults` suite, library side: what the lab and the CLI call to write and read files
// (ui/io: SafeFile, savePreset, the trace CSV writer, the session settings, BoundedReader,
// loadPreset, presetFromCsvComments, RunBudget), under real faults made by FaultEnv.h.
#include "FaultEnv.h"

#include "io/BoundedReader.h"
#include "io/Preset.h"
#include "io/RunBudget.h"
#include "io/SafeFile.h"
#include "io/SessionSettings.h"
#include "io/TraceExport.h"
#include "sim/Scenario.h"

#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <functional>

using namespace hsmc;

namespace {

const QByteArray kOld = "the old file: every byte of it must survive\n";

// One way to make writes fail. Each leaves `dir` with kOld in dir/old.* files that must survive.
struct Fault {
    QString name;
    std::function<bool(QString& why)> arm;  // after the old files exist; false: skip, why says
};

core::Scenario paper()
{
    return core::Scenario::paper("pendubot");
}

}  // namespace

class TestFaultsFiles : public QObject {
    Q_OBJECT

private slots:
    void saveOntoAFullDisk_data();
    void saveOntoAFullDisk();
    void saveOntoAFileSizeLimit_data();
    void saveOntoAFileSizeLimit();
    void devicesAreWrittenInPlace();
    void aFifoIsWrittenInPlaceOrRefusedAtOnce();
    void otherSpecialTargetsAreRefused();
    void specialInputsAreBounded();
    void csvCommentsAreReadBounded();
    void budgetsRefuseWhatWouldNotFit();
    void invalidJsonFilesAreRefusedByKeyPath_data();
    void invalidJsonFilesAreRefusedByKeyPath();
    void sessionBooleansAreStrict();

private:
    // The writers under test: each saves something to path and says why it failed.
    static bool write(const QString& kind, const QString& path, QString& error);
    // The file that must survive: an old session for the session writer, kOld for the others.
    static QByteArray prepareOld(const QString& kind, const QString& path);
};

QByteArray TestFaultsFiles::prepareOld(const QString& kind, const QString& path)
{
    if (kind == "session") {
        QSettings old(path, io::SessionSettings::format());
        old.setValue(QStringLiteral("plots/overlay"), false);
        if (!io::SessionSettings::sync(old).isEmpty()) return {};
    } else if (!test::putFile(path, kOld)) {
        return {};
    }
    return test::fileBytes(path);
}

bool TestFaultsFiles::write(const QString& kind, const QString& path, QString& error)
{
    if (kind == "small atomic write") return io::writeFileAtomically(path, "{\"tiny\": true}\n", &error);
    if (kind == "preset") return io::savePreset(path, paper(), {QStringLiteral("a name"), {}}, &error);
    if (kind == "trace CSV") {
        std::vector<core::Sample> a(50), b(50);
        for (std::size_t k = 0; k < a.size(); ++k) a[k].t = b[k].t = 0.001 * static_cast<double>(k);
        return io::exportTraceCsv(path, paper(), a, b, &error);
    }
    if (kind == "session") {
        QSettings s(path, io::SessionSettings::format());
        s.setValue(QStringLiteral("window/geometry"), QByteArray(3000, 'g'));
        s.setValue(QStringLiteral("plots/overlay"), true);
        error = io::SessionSettings::sync(s);
        return error.isEmpty();
    }
    error = QStringLiteral("unknown writer");
    return false;
}

void TestFaultsFiles::saveOntoAFullDisk_data()
{
    QTest::addColumn<QString>("kind");
    for (const char* k : {"small atomic write", "preset", "trace CSV", "session"}) QTest::newRow(k) << k;
}

void TestFaultsFiles::saveOntoAFullDisk()
{
    QFETCH(QString, kind);
    test::FullDisk disk;
    if (!disk.ok()) QSKIP(qPrintable("no full tmpfs: " + disk.why() + " (the file-size limit case covers it)"));
    const QString path = disk.filePath(QStringLiteral("old.file"));
    const QByteArray oldBytes = prepareOld(kind, path);
    QVERIFY(!oldBytes.isEmpty());
    QVERIFY2(disk.fill(), "the tmpfs did not fill up");
    const QStringList before = test::filesIn(disk.path());
    QString error;
    const bool saved = write(kind, path, error);
    QVERIFY2(!saved, "a save onto a full disk reported success");
    QVERIFY2(error.contains(QStringLiteral("NOT saved")) && error.contains(QStringLiteral("No space left on device")),
             qPrintable(error));
    QCOMPARE(test::fileBytes(path), oldBytes);
    QCOMPARE(test::filesIn(disk.path()), before);
    if (kind == "session")  // the old session itself, readable (QSettings' cache is not the file)
        QCOMPARE(QJsonDocument::fromJson(test::fileBytes(path)).object()["values"].toObject()["plots/overlay"],
                 QJsonValue(false));
}

void TestFaultsFiles::saveOntoAFileSizeLimit_data()
{
    saveOntoAFullDisk_data();
}

void TestFaultsFiles::saveOntoAFileSizeLimit()
{
    QFETCH(QString, kind);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("old.file"));
    const QByteArray oldBytes = prepareOld(kind, path);
    QVERIFY(!oldBytes.isEmpty());
    const QStringList before = test::filesIn(dir.path());
    QString error;
    bool saved = false;
    {
        // Below what each writer writes (15 bytes for the smallest, in one buffered write), above
        // the lock file QSettings makes first.
        test::FileSizeLimit limit(kind == "small atomic write" ? 12 : 1000);
        QVERIFY(limit.ok());
        saved = write(kind, path, error);
    }
    QVERIFY2(!saved, "the save reported success");
    QVERIFY2(error.contains(QFileInfo(path).fileName()) && error.contains(QStringLiteral("NOT saved")) &&
                 error.contains(QStringLiteral("File too large")),
             qPrintable(error));
    QCOMPARE(test::fileBytes(path), oldBytes);
    QCOMPARE(test::filesIn(dir.path()), before);
}

void TestFaultsFiles::devicesAreWrittenInPlace()
{
    if (!test::isRoot()) QSKIP("mknod needs root: no device node of the test's own");
    QTemporaryDir dir;
    const QString null = test::makeCharDevice(dir, QStringLiteral("null"), 1, 3);
    const QString full = test::makeCharDevice(dir, QStringLiteral("full"), 1, 7);
    QVERIFY(!null.isEmpty() && !full.isEmpty());
    QString error;
    // A save onto a null device works and leaves it a device (root could otherwise rename a
    // regular file over it).
    QVERIFY2(io::savePreset(null, paper(), &error), qPrintable(error));
    QVERIFY(test::isCharDevice(null, 1, 3));
    std::vector<core::Sample> rows(1000);
    QVERIFY2(io::exportTraceCsv(null, paper(), rows, rows, &error), qPrintable(error));
    QVERIFY(test::isCharDevice(null, 1, 3));
    // A device that is full says so, and stays a device.
    QVERIFY(!io::savePreset(full, paper(), &error));
    QVERIFY2(error.contains(QStringLiteral("No space left on device")) && error.contains(QStringLiteral("NOT saved")),
             qPrintable(error));
    QVERIFY(test::isCharDevice(full, 1, 7));
    // No temporary file beside them.
    QCOMPARE(test::filesIn(dir.path()), (QStringList{QStringLiteral("full"), QStringLiteral("null")}));
}

void TestFaultsFiles::aFifoIsWrittenInPlaceOrRefusedAtOnce()
{
    QTemporaryDir dir;
    const QString fifo = test::makeFifo(dir, QStringLiteral("pipe"));
    QVERIFY(!fifo.isEmpty());
    // Nobody reads: refused at once, not blocked on.
    QElapsedTimer clock;
    clock.start();
    QString error;
    QVERIFY(!io::savePreset(fifo, paper(), &error));
    QVERIFY2(error.contains(QStringLiteral("no program is reading")), qPrintable(error));
    QVERIFY2(clock.elapsed() < 5000, "the save waited for a reader");
    QVERIFY(test::isFifo(fifo));
    // Someone reads: the preset arrives, whole, and the FIFO stays a FIFO.
    test::FifoDrain drain(fifo);
    QVERIFY(drain.ok());
    QVERIFY2(io::savePreset(fifo, paper(), &error), qPrintable(error));
    QCOMPARE(drain.take(), io::presetToJson(paper()));
    QVERIFY(test::isFifo(fifo));
}

void TestFaultsFiles::otherSpecialTargetsAreRefused()
{
    QTemporaryDir dir;
    QString error;
    QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("folder.json")));
    QVERIFY(!io::savePreset(dir.filePath(QStringLiteral("folder.json")), paper(), &error));
    QVERIFY2(error.contains(QStringLiteral("it is a folder")), qPrintable(error));
    if (test::isRoot()) {
        const QString block = test::makeBlockDevice(dir, QStringLiteral("disk"));
        QVERIFY(!block.isEmpty());
        QVERIFY(!io::writeFileAtomically(block, "x", &error));
        QVERIFY2(error.contains(QStringLiteral("block device")), qPrintable(error));
        QVERIFY(test::isBlockDevice(block));
    }
}

void TestFaultsFiles::specialInputsAreBounded()
{
    QTemporaryDir dir;
    QElapsedTimer clock;
    // A FIFO with no writer reads as empty at once.
    const QString fifo = test::makeFifo(dir, QStringLiteral("in"));
    clock.start();
    auto r = io::loadPreset(fifo);
    QVERIFY(!r.ok());
    QVERIFY2(r.error.contains(QStringLiteral("is empty")), qPrintable(r.error));
    QVERIFY2(clock.elapsed() < 5000, "reading a FIFO with no writer blocked");
    // A writer that never writes: refused after the idle timeout.
    {
        test::SilentFifoWriter silent(fifo);
        QVERIFY(silent.ok());
        io::BoundedReader::Limits l;
        l.idleTimeoutMs = 200;
        QString error;
        clock.restart();
        QVERIFY(!io::BoundedReader::read(fifo, l, &error));
        QVERIFY2(error.contains(QStringLiteral("nothing arrived")), qPrintable(error));
        QVERIFY(clock.elapsed() < 5000);
    }
    // A folder.
    r = io::loadPreset(dir.path());
    QVERIFY2(!r.ok() && r.error.contains(QStringLiteral("folder")), qPrintable(r.error));
    // An endless device: read up to the bound, then refused.
    if (test::isRoot()) {
        const QString zero = test::makeCharDevice(dir, QStringLiteral("zero"), 1, 5);
        QVERIFY(!zero.isEmpty());
        clock.restart();
        r = io::loadPreset(zero);
        QVERIFY(!r.ok());
        QVERIFY2(r.error.contains(QStringLiteral("larger than 1 MiB")), qPrintable(r.error));
        QVERIFY2(clock.elapsed() < 5000, "reading an endless device took long");
    }
    // A regular file over the bound is refused before reading.
    const QString big = dir.filePath(QStringLiteral("big.json"));
    QFile f(big);
    QVERIFY(f.open(QIODevice::WriteOnly) && f.resize(io::kMaxPresetBytes + 1));
    f.close();
    r = io::loadPreset(big);
    QVERIFY2(!r.ok() && r.error.contains(QStringLiteral("too large for a preset")), qPrintable(r.error));
}

void TestFaultsFiles::csvCommentsAreReadBounded()
{
    QTemporaryDir dir;
    // A 300 MB "comment line" (sparse: it costs no disk): refused after at most the bound.
    const QString huge = dir.filePath(QStringLiteral("huge.csv"));
    QFile f(huge);
    QVERIFY(f.open(QIODevice::WriteOnly) && f.write("#") == 1 && f.resize(300LL << 20));
    f.close();
    QElapsedTimer clock;
    clock.start();
    const auto r = io::presetFromCsvComments(huge);
    QVERIFY(!r.ok());
    QVERIFY2(r.error.contains(QStringLiteral("larger than 2 MiB")), qPrintable(r.error));
    QVERIFY2(clock.elapsed() < 10000, "the whole line was read");
    // A real trace: its preset comes back although the file is read only to the end marker.
    const QString trace = dir.filePath(QStringLiteral("trace.csv"));
    std::vector<core::Sample> rows(20000);
    QString error;
    QVERIFY2(io::exportTraceCsv(trace, paper(), rows, rows, &error), qPrintable(error));
    const auto back = io::presetFromCsvComments(trace);
    QVERIFY2(back.ok(), qPrintable(back.error));
    // From a FIFO too (a CSV piped in): its head waits in the pipe, held open by a writer that
    // never closes — reading stops at the end marker, not at the end of the stream.
    const QString fifo = test::makeFifo(dir, QStringLiteral("csv"));
    const int fd = ::open(test::nativePath(fifo).constData(), O_RDWR | O_NONBLOCK);
    QVERIFY(fd >= 0);
    const QByteArray head = test::fileBytes(trace).left(32 * 1024);
    QCOMPARE(::write(fd, head.constData(), static_cast<std::size_t>(head.size())), static_cast<ssize_t>(head.size()));
    const auto piped = io::presetFromCsvComments(fifo);
    ::close(fd);
    QVERIFY2(piped.ok(), qPrintable(piped.error));
}

void TestFaultsFiles::budgetsRefuseWhatWouldNotFit()
{
    // The case from the field: Ts = 1e-9 s for 1 s is 10^9 + 1 rows.
    core::Scenario s = paper();
    s.sim.ts = 1e-9;
    s.duration = 1.0;
    QCOMPARE(io::RunBudget::samplesOf(s), 1e9 + 1);
    for (const io::RunBudget& b : {io::RunBudget::cliTrace(), io::RunBudget::dashboardExport()}) {
        const auto why = b.check(s);
        QVERIFY(why.has_value());
        QVERIFY2(why->contains(QStringLiteral("budget of 10000000 samples")), qPrintable(*why));
    }
    QVERIFY(io::RunBudget::cliTrace().check(s)->contains(QStringLiteral("--max-samples")));
    // 10^6 s at 1 ms.
    s = paper();
    s.duration = 1e6;
    QVERIFY(io::RunBudget::cliTrace().check(s).has_value());
    // Exactly at the budget: accepted; one more: refused.
    s.sim.ts = 1e-3;
    s.duration = (10'000'000 - 1) * 1e-3;
    QVERIFY(!io::RunBudget::cliTrace().check(s).has_value());
    s.duration = 10'000'000 * 1e-3;
    QVERIFY(io::RunBudget::cliTrace().check(s).has_value());
    // The byte budget, before the run, from the fewest bytes a row can take.
    io::RunBudget small = io::RunBudget::cliTrace();
    small.maxBytes = 1000;
    s = paper();  // 5001 rows
    const auto why = small.check(s, 2 * 18);
    QVERIFY(why.has_value());
    QVERIFY2(why->contains(QStringLiteral("budget of 1000 bytes")) && why->contains(QStringLiteral("--max-bytes")),
             qPrintable(*why));
    // And while writing: a SafeFile with a byte budget stops at it, keeping the old file.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("old.csv"));
    QVERIFY(test::putFile(path, kOld));
    io::SafeFile file(path);
    file.setByteBudget(100, QStringLiteral("raise it with --max-bytes N"));
    QVERIFY(file.open(QIODevice::WriteOnly));
    QCOMPARE(file.write(QByteArray(60, 'a')), qint64(60));
    QCOMPARE(file.write(QByteArray(60, 'b')), qint64(-1));
    QVERIFY(!file.commit());
    QVERIFY2(file.errorString().contains(QStringLiteral("budget of 100 bytes")), qPrintable(file.errorString()));
    QCOMPARE(test::fileBytes(path), kOld);
}

void TestFaultsFiles::invalidJsonFilesAreRefusedByKeyPath_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("expected");
    const QByteArray good = io::presetToJson(paper());
    auto replaced = [&](const char* from, const QByteArray& to) { return QByteArray(good).replace(from, to); };
    QTest::newRow("duplicate duration, the second valid")
        << replaced("\"duration\": 5", "\"duration\": -1, \"duration\": 0.3") << "duration: the key appears twice";
    QTest::newRow("raw NUL in a string") << replaced("\"controller\": \"hrsmc\"",
                                                     QByteArray("\"controller\": \"hr\0smc\"", 22))
                                         << "'lanes[0].controller': a raw control character (U+0000)";
    QTest::newRow("lone surrogate") << replaced("\"controller\": \"hrfsmc\"", "\"controller\": \"\\ud800\"")
                                    << "'lanes[1].controller': \\ud800 is half of a UTF-16 surrogate pair";
}

void TestFaultsFiles::invalidJsonFilesAreRefusedByKeyPath()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bad.json"));
    QVERIFY(test::putFile(path, json));
    const auto r = io::loadPreset(path);
    QVERIFY2(!r.ok(), "accepted");
    QVERIFY2(r.error.startsWith(QStringLiteral("not valid JSON: ")) && r.error.contains(expected), qPrintable(r.error));
}

void TestFaultsFiles::sessionBooleansAreStrict()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("session.json"));
    QVERIFY(test::putFile(path, R"({"format": "hsmc-lab session", "version": 1, "values": {
        "plots/overlay": "maybe", "plots/presentation": true, "session/cleanExit": "false",
        "plots/rate": "fast", "plots/window": 20}})"));
    QSettings s(path, io::SessionSettings::format());
    QString problem;
    QCOMPARE(io::SessionSettings::boolValue(s, QStringLiteral("plots/overlay"), false, &problem), false);
    QVERIFY2(problem.contains(QStringLiteral("plots/overlay")) && problem.contains(QStringLiteral("maybe")),
             qPrintable(problem));
    // With true as the fallback, "maybe" is still not read as true... it is the fallback.
    problem.clear();
    QCOMPARE(io::SessionSettings::boolValue(s, QStringLiteral("plots/overlay"), true, &problem), true);
    QVERIFY(!problem.isEmpty());
    problem.clear();
    QCOMPARE(io::SessionSettings::boolValue(s, QStringLiteral("plots/presentation"), false, &problem), true);
    QCOMPARE(io::SessionSettings::boolValue(s, QStringLiteral("session/cleanExit"), true, &problem), false);
    QVERIFY(problem.isEmpty());
    QCOMPARE(io::SessionSettings::numberValue(s, QStringLiteral("plots/window"), 5.0, &problem), 20.0);
    QCOMPARE(io::SessionSettings::numberValue(s, QStringLiteral("plots/rate"), 1.0, &problem), 1.0);
    QVERIFY2(problem.contains(QStringLiteral("fast")), qPrintable(problem));
    // A session file that is not JSON, or has a duplicate key, reads as empty (defaults).
    QVERIFY(test::putFile(path, R"({"values": {"plots/overlay": true, "plots/overlay": false}})"));
    QSettings dup(path, io::SessionSettings::format());
    QCOMPARE(dup.status(), QSettings::FormatError);
    QVERIFY(!dup.contains(QStringLiteral("plots/overlay")));
}

QTEST_GUILESS_MAIN(TestFaultsFiles)
#include "tst_faults_files.moc"
