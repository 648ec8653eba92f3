// SPDX-License-Identifier: MIT
// The `faults` suite through hsmc-cli itself (QProcess): full disks, file-size limits, device
// nodes and FIFOs of the test's own making, special-file inputs, over-budget runs, invalid
// JSON, and the small command-line cases of issue 11.
#include "CliRun.h"
#include "FaultEnv.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <functional>

#include <grp.h>

namespace {

struct Result {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
    qint64 ms = 0;
};

struct Options {
    std::function<void()> childSetup;  // runs in the child before exec
    QString stdoutFile;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
};

Result cli(const QStringList& args, const Options& o = {})
{
    QProcess p;
    if (o.childSetup) p.setChildProcessModifier(o.childSetup);
    if (!o.stdoutFile.isEmpty()) p.setStandardOutputFile(o.stdoutFile);
    p.setProcessEnvironment(o.env);
    QElapsedTimer clock;
    clock.start();
    p.start(QStringLiteral(HSMC_CLI_PATH), args);
    Result r;
    if (!p.waitForFinished(120'000)) {
        p.kill();
        p.waitForFinished();
        r.exitCode = -3;  // hung
    } else {
        r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    }
    r.ms = clock.elapsed();
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

const QByteArray kOld = "t,x1\n0,0.1\nthe old trace\n";
const QStringList kRun{"run", "--controller", "hrsmc"};

QString message(const Result& r)
{
    return QStringLiteral("exit %1\nstdout: %2\nstderr: %3")
        .arg(r.exitCode)
        .arg(QString::fromUtf8(r.out.left(400)), QString::fromUtf8(r.err.left(800)));
}

// A preset file: the paper's Pendubot with some text replaced.
QString presetWith(const QTemporaryDir& dir, const QString& name, const QByteArray& from, const QByteArray& to)
{
    QFile in(QStringLiteral(":/presets/pendubot-paper-k1-0.01.json"));
    QByteArray json;
    if (in.open(QIODevice::ReadOnly)) json = in.readAll();
    if (!from.isEmpty()) json.replace(from, to);
    const QString path = dir.filePath(name);
    hsmc::test::putFile(path, json);
    return path;
}

}  // namespace

class TestFaultsCli : public QObject {
    Q_OBJECT

private slots:
    void csvOntoAFullDisk();
    void csvOntoAFileSizeLimit();
    void csvOntoDevices();
    void csvOntoANullDeviceAsAnotherUser();
    void csvOntoAFifo();
    void metricsThatCannotBeWrittenExit1();
    void specialPresetInputs();
    void overBudgetRunsAreRefused_data();
    void overBudgetRunsAreRefused();
    void theByteBudgetStopsAWriteMidway();
    void invalidJsonPresets_data();
    void invalidJsonPresets();
    void smallCommandLineCases_data();
    void smallCommandLineCases();
    void noArgumentsIsUsageOnStderr();
    void aFallingPlantIsAStop_data();
    void aFallingPlantIsAStop();
    void theLabsExportRefusesAnOverBudgetRunAndStopsAtAFall();
};

void TestFaultsCli::csvOntoAFullDisk()
{
    hsmc::test::FullDisk disk;
    if (!disk.ok()) QSKIP(qPrintable("no full tmpfs: " + disk.why() + " (the file-size limit case covers it)"));
    const QString csv = disk.filePath(QStringLiteral("trace.csv"));
    QVERIFY(hsmc::test::putFile(csv, kOld));
    QVERIFY(disk.fill());
    const QStringList before = hsmc::test::filesIn(disk.path());
    // The case: 6 rows, a small write that a buffered writer would lose silently.
    const Result r = cli(kRun + QStringList{"--duration", "0.005", "--csv", csv});
    QVERIFY2(r.exitCode == 1, qPrintable(message(r)));
    QVERIFY2(r.err.contains("NOT saved") && r.err.contains("No space left on device"), qPrintable(message(r)));
    QVERIFY2(r.out.isEmpty(), "metrics printed for a trace that was not written");
    QCOMPARE(hsmc::test::fileBytes(csv), kOld);
    QCOMPARE(hsmc::test::filesIn(disk.path()), before);
}

void TestFaultsCli::csvOntoAFileSizeLimit()
{
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("trace.csv"));
    QVERIFY(hsmc::test::putFile(csv, kOld));
    Options o;
    o.childSetup = hsmc::test::fileSizeLimitChild(4096);
    const Result r = cli(kRun + QStringList{"--duration", "0.05", "--csv", csv}, o);
    QVERIFY2(r.exitCode == 1, qPrintable(message(r)));
    QVERIFY2(r.err.contains("NOT saved") && r.err.contains("File too large"), qPrintable(message(r)));
    QCOMPARE(hsmc::test::fileBytes(csv), kOld);
    QCOMPARE(hsmc::test::filesIn(dir.path()), QStringList{QStringLiteral("trace.csv")});
}

void TestFaultsCli::csvOntoDevices()
{
    if (!hsmc::test::isRoot()) QSKIP("mknod needs root: no device node of the test's own");
    QTemporaryDir dir;
    const QString null = hsmc::test::makeCharDevice(dir, QStringLiteral("null"), 1, 3);
    const QString full = hsmc::test::makeCharDevice(dir, QStringLiteral("full"), 1, 7);
    QVERIFY(!null.isEmpty() && !full.isEmpty());
    Result r = cli(kRun + QStringList{"--csv", null});
    QVERIFY2(r.exitCode == 0, qPrintable(message(r)));
    QVERIFY2(r.out.contains("settling"), qPrintable(message(r)));
    QVERIFY(hsmc::test::isCharDevice(null, 1, 3));  // still the device, not a 63 KB CSV
    r = cli(kRun + QStringList{"--csv", full});
    QVERIFY2(r.exitCode == 1, qPrintable(message(r)));
    QVERIFY2(r.err.contains("No space left on device"), qPrintable(message(r)));
    QVERIFY(hsmc::test::isCharDevice(full, 1, 7));
    QCOMPARE(hsmc::test::filesIn(dir.path()), (QStringList{QStringLiteral("full"), QStringLiteral("null")}));
}

void TestFaultsCli::csvOntoANullDeviceAsAnotherUser()
{
    if (!hsmc::test::isRoot()) QSKIP("needs root to make the device and to become another user");
    QTemporaryDir dir;
    QVERIFY(QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner |
                                                  QFile::ReadGroup | QFile::ExeGroup | QFile::ReadOther |
                                                  QFile::ExeOther));
    const QString null = hsmc::test::makeCharDevice(dir, QStringLiteral("null"), 1, 3);
    QVERIFY(!null.isEmpty());
    Options o;
    // The executable's libraries must be readable by that user: Qwt may sit in root's cache.
    const QString qwt = QStringLiteral(HSMC_QWT_LIBRARY);
    if (!qwt.isEmpty()) {
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("lib")));
        // Every name the library goes by (libqwt.so, its soname, the real file), as copies.
        const QString real = QFileInfo(qwt).canonicalFilePath();
        const QDir from = QFileInfo(qwt).absoluteDir();
        for (const QFileInfo& f : from.entryInfoList({QStringLiteral("libqwt*")}, QDir::Files))
            if (f.canonicalFilePath() == real)
                QVERIFY(QFile::copy(real, dir.filePath(QStringLiteral("lib/") + f.fileName())));
        for (const QString& f : QDir(dir.filePath(QStringLiteral("lib"))).entryList(QDir::Files))
            QFile::setPermissions(dir.filePath(QStringLiteral("lib/") + f),
                                  QFile::ReadOwner | QFile::ReadGroup | QFile::ReadOther);
        QFile::setPermissions(dir.filePath(QStringLiteral("lib")),
                              QFile::ReadOwner | QFile::ExeOwner | QFile::ReadOther | QFile::ExeOther);
        o.env.insert(QStringLiteral("LD_LIBRARY_PATH"), dir.filePath(QStringLiteral("lib")));
    }
    o.env.insert(QStringLiteral("HOME"), dir.path());
    o.childSetup = [] {
        const gid_t nogroup = 65534;
        ::setgroups(1, &nogroup);
        if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(99);
    };
    const Result r = cli(kRun + QStringList{"--csv", null}, o);
    if (r.exitCode == 99) QSKIP("could not become the user nobody");
    if (r.exitCode == 127 || r.err.contains("error while loading shared libraries"))
        QSKIP(qPrintable("hsmc-cli cannot start as nobody here: " + QString::fromUtf8(r.err)));
    QVERIFY2(r.exitCode == 0, qPrintable(message(r)));
    QVERIFY(hsmc::test::isCharDevice(null, 1, 3));
}

void TestFaultsCli::csvOntoAFifo()
{
    QTemporaryDir dir;
    const QString fifo = hsmc::test::makeFifo(dir, QStringLiteral("trace.fifo"));
    QVERIFY(!fifo.isEmpty());
    // Nobody reads: exit 1 at once, with the reason; the FIFO stays a FIFO.
    Result r = cli(kRun + QStringList{"--csv", fifo});
    QVERIFY2(r.exitCode == 1 && r.err.contains("no program is reading"), qPrintable(message(r)));
    QVERIFY2(r.ms < 30000, "hsmc-cli waited for a reader");
    QVERIFY(hsmc::test::isFifo(fifo));
    // A reader: the whole CSV arrives through it (header + 5001 rows).
    hsmc::test::FifoDrain drain(fifo);
    QVERIFY(drain.ok());
    r = cli(kRun + QStringList{"--csv", fifo});
    QVERIFY2(r.exitCode == 0, qPrintable(message(r)));
    const QByteArray csv = drain.take();
    QVERIFY(csv.startsWith("t,x1,x2,x3,x4,u,"));
    QCOMPARE(csv.count('\n'), 5002);
    QVERIFY(hsmc::test::isFifo(fifo));
}

void TestFaultsCli::metricsThatCannotBeWrittenExit1()
{
    QTemporaryDir dir;
    const QString fifo = hsmc::test::makeFifo(dir, QStringLiteral("trace.fifo"));
    hsmc::test::FifoDrain drain(fifo);  // the CSV goes here and is fine
    Options o;
    o.stdoutFile = dir.filePath(QStringLiteral("metrics.txt"));
    o.childSetup = hsmc::test::fileSizeLimitChild(100);  // the metrics table is ~1 kB
    const Result r = cli(kRun + QStringList{"--csv", fifo}, o);
    QVERIFY2(r.exitCode == 1, qPrintable(message(r)));
    QVERIFY2(r.err.contains("the metrics were not printed") && r.err.contains("File too large"),
             qPrintable(message(r)));
    QVERIFY(!drain.take().isEmpty());
    if (hsmc::test::isRoot()) {
        // Standard output on a full device (one of the test's own).
        const QString full = hsmc::test::makeCharDevice(dir, QStringLiteral("full"), 1, 7);
        Options d;
        d.stdoutFile = full;
        const QString null = hsmc::test::makeCharDevice(dir, QStringLiteral("null"), 1, 3);
        const Result f = cli(kRun + QStringList{"--csv", null}, d);
        QVERIFY2(f.exitCode == 1 && f.err.contains("No space left on device"), qPrintable(message(f)));
        // And the usage text too: --help onto a full output is exit 1, not a silent 0.
        const Result h = cli({"--help"}, d);
        QVERIFY2(h.exitCode == 1, qPrintable(message(h)));
    }
}

void TestFaultsCli::specialPresetInputs()
{
    QTemporaryDir dir;
    QTemporaryDir out;
    const QString csv = out.filePath(QStringLiteral("never.csv"));
    // A FIFO with no writer: refused at once ("empty"), nothing written.
    const QString fifo = hsmc::test::makeFifo(dir, QStringLiteral("preset.fifo"));
    Result r = cli(kRun + QStringList{"--preset", fifo, "--csv", csv});
    QVERIFY2(r.exitCode == 2 && r.err.contains("is empty"), qPrintable(message(r)));
    QVERIFY2(r.ms < 30000, "hsmc-cli blocked on the FIFO");
    QVERIFY(!QFileInfo::exists(csv));
    // A folder.
    r = cli(kRun + QStringList{"--preset", dir.path(), "--csv", csv});
    QVERIFY2(r.exitCode == 2 && r.err.contains("folder"), qPrintable(message(r)));
    if (hsmc::test::isRoot()) {
        // An endless device: read to the bound (1 MiB), then refused; memory stays small.
        const QString zero = hsmc::test::makeCharDevice(dir, QStringLiteral("zero"), 1, 5);
        r = cli(kRun + QStringList{"--preset", zero, "--csv", csv});
        QVERIFY2(r.exitCode == 2 && r.err.contains("larger than 1 MiB"), qPrintable(message(r)));
        QVERIFY2(r.ms < 30000, "reading the endless device took long");
    }
    QVERIFY(!QFileInfo::exists(csv));
}

void TestFaultsCli::overBudgetRunsAreRefused_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("expected");
    QTest::newRow("--duration 1e6 (~330 GB of CSV)")
        << QStringList{"--duration", "1e6"} << "budget of 10000000 samples (raise it with --max-samples N)";
    QTest::newRow("Ts = 1e-9 for 1 s is 10^9 + 1 samples")
        << QStringList{"--ts", "1e-9", "--duration", "1"} << "1000000001 samples";
    QTest::newRow("a lowered sample budget")
        << QStringList{"--duration", "20", "--max-samples", "10000"} << "budget of 10000 samples";
    QTest::newRow("a byte budget even the smallest rows pass")
        << QStringList{"--max-bytes", "64K"} << "budget of 65536 bytes (raise it with --max-bytes N)";
    QTest::newRow("a preset's huge duration is the budget's, not --duration's")
        << QStringList{"--preset", "DURATION-1e300"} << "budget of 10000000 samples";
}

void TestFaultsCli::overBudgetRunsAreRefused()
{
    QFETCH(QStringList, args);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    for (QString& a : args)
        if (a == "DURATION-1e300") a = presetWith(dir, "huge.json", "\"duration\": 5,", "\"duration\": 1e300,");
    const QString csv = dir.filePath(QStringLiteral("trace.csv"));
    QVERIFY(hsmc::test::putFile(csv, kOld));
    const Result r = cli(kRun + args + QStringList{"--csv", csv});
    QVERIFY2(r.exitCode == 2, qPrintable(message(r)));
    QVERIFY2(r.err.contains(expected.toUtf8()), qPrintable(message(r)));
    QVERIFY2(!r.err.contains("--duration: at most"), qPrintable(message(r)));
    QVERIFY2(r.ms < 30000, "the refusal came after running");
    QCOMPARE(hsmc::test::fileBytes(csv), kOld);
    // Raised, the same run goes (the lowered-budget case).
    if (args.contains("--max-samples")) {
        const Result ok = cli(kRun + QStringList{"--duration", "20", "--max-samples", "20001", "--csv", csv});
        QVERIFY2(ok.exitCode == 0, qPrintable(message(ok)));
    }
}

void TestFaultsCli::theByteBudgetStopsAWriteMidway()
{
    // 5001 rows fit in 64 KiB only at 13 bytes a row: the rows are longer, so the budget is hit
    // while writing, and the old file is kept.
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("trace.csv"));
    QVERIFY(hsmc::test::putFile(csv, kOld));
    const Result r = cli(kRun + QStringList{"--max-bytes", "200K", "--csv", csv});
    QVERIFY2(r.exitCode == 1, qPrintable(message(r)));
    QVERIFY2(r.err.contains("NOT saved") && r.err.contains("budget of 204800 bytes") && r.err.contains("--max-bytes"),
             qPrintable(message(r)));
    QCOMPARE(hsmc::test::fileBytes(csv), kOld);
    const Result ok = cli(kRun + QStringList{"--max-bytes", "8M", "--csv", csv});
    QVERIFY2(ok.exitCode == 0, qPrintable(message(ok)));
}

void TestFaultsCli::invalidJsonPresets_data()
{
    QTest::addColumn<QByteArray>("from");
    QTest::addColumn<QByteArray>("to");
    QTest::addColumn<QString>("expected");
    QTest::newRow("duplicate key, last one valid")
        << QByteArray("\"duration\": 5,") << QByteArray("\"duration\": -1, \"duration\": 0.3,")
        << "duration: the key appears twice";
    QTest::newRow("raw NUL in a string") << QByteArray("\"name\": \"Pendubot")
                                         << QByteArray("\"name\": \"Pen\0dubot", 18)
                                         << "'name': a raw control character";
    QTest::newRow("lone surrogate") << QByteArray("\"name\": \"Pendubot") << QByteArray("\"name\": \"\\ud800Pendubot")
                                    << "'name': \\ud800 is half of a UTF-16 surrogate pair";
}

void TestFaultsCli::invalidJsonPresets()
{
    QFETCH(QByteArray, from);
    QFETCH(QByteArray, to);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const QString preset = presetWith(dir, QStringLiteral("bad.json"), from, to);
    QVERIFY(hsmc::test::fileBytes(preset).contains(to));
    const QString csv = dir.filePath(QStringLiteral("trace.csv"));
    const Result r = cli(kRun + QStringList{"--preset", preset, "--csv", csv});
    QVERIFY2(r.exitCode == 2 && r.err.contains(expected.toUtf8()), qPrintable(message(r)));
    QVERIFY(!QFileInfo::exists(csv));
}

void TestFaultsCli::smallCommandLineCases_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("expected");  // in stderr
    QTest::newRow("Ts longer than the duration")
        << QStringList{"--ts", "1", "--duration", "0.2"} << 2 << "shorter than one sample period Ts";
    QTest::newRow("a gain given twice") << QStringList{"--gains", "c1=1,c1=2"} << 2 << "'c1' is given twice";
    QTest::newRow("c01 is not c1") << QStringList{"--gains", "c01=5"} << 2 << "unknown controller parameter 'c01'";
    QTest::newRow("--substeps with a leading space") << QStringList{"--substeps", " 4"} << 2 << "--substeps: ' 4'";
    QTest::newRow("--substeps with a trailing space") << QStringList{"--substeps", "4 "} << 2 << "--substeps: '4 '";
    QTest::newRow("--seed with spaces") << QStringList{"--seed", " 7 "} << 2 << "--seed: ' 7 '";
    QTest::newRow("--seed with a sign") << QStringList{"--seed", "+7"} << 2 << "--seed: '+7'";
    QTest::newRow("--max-samples with a space") << QStringList{"--max-samples", " 10"} << 2 << "--max-samples: ' 10'";
    QTest::newRow("--ts with a space (as before)") << QStringList{"--ts", " 0.001"} << 2 << "not a finite number";
    QTest::newRow("--substeps out of the core's range")
        << QStringList{"--substeps", "20000"} << 2 << "substeps must be between 1 and 10000";
    QTest::newRow("a preset field out of range names the field")
        << QStringList{"--preset", "TS-2"} << 2 << "simulation.ts: the sample period Ts must be at most 1 s";
    QTest::newRow("whole numbers still work")
        << QStringList{"--substeps", "2", "--seed", "7", "--duration", "0.1"} << 0 << "";
}

void TestFaultsCli::smallCommandLineCases()
{
    QFETCH(QStringList, args);
    QFETCH(int, exitCode);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    for (QString& a : args)
        if (a == "TS-2") a = presetWith(dir, "ts.json", "\"ts\": 0.001", "\"ts\": 2");
    const QString csv = dir.filePath(QStringLiteral("trace.csv"));
    const Result r = cli(kRun + args + QStringList{"--csv", csv});
    QVERIFY2(r.exitCode == exitCode, qPrintable(message(r)));
    QVERIFY2(r.err.contains(expected.toUtf8()), qPrintable(message(r)));
    QCOMPARE(QFileInfo::exists(csv), exitCode == 0);
    if (exitCode == 2) QVERIFY2(!r.err.contains("--duration: at most"), qPrintable(message(r)));
}

void TestFaultsCli::noArgumentsIsUsageOnStderr()
{
    const Result r = cli({});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.out.isEmpty(), qPrintable(message(r)));
    QVERIFY2(r.err.contains("Usage: hsmc-cli <command>") && r.err.contains("Exit codes"), qPrintable(message(r)));
    // Asked for, the usage is output: stdout, exit 0.
    const Result h = cli({"--help"});
    QCOMPARE(h.exitCode, 0);
    QVERIFY(h.out.contains("Usage: hsmc-cli <command>"));
    QVERIFY(h.err.isEmpty());
}

void TestFaultsCli::aFallingPlantIsAStop_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("expected");
    // Next to the Pendubot's singular weight lambda1 ≈ 1.896 the law's denominator nearly
    // vanishes and the links fall; on the cart a negative lambda2 makes the layers fight.
    QTest::newRow("Pendubot") << QStringList{"--gains", "lambda1=1.92"} << "fell at t = ";
    QTest::newRow("cart double pendulum")
        << QStringList{"--plant", "cart-double-pendulum", "--gains", "lambda2=-0.317"} << "fell at t = ";
}

void TestFaultsCli::aFallingPlantIsAStop()
{
    // A plant past its envelope (an absolute angle more than 90° from upright, or the cart off
    // its track) is not a success: exit 3, the time and the state that left, nothing settled.
    QFETCH(QStringList, args);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("fall.csv"));
    const Result r = cli(kRun + args + QStringList{"--csv", csv});
    QVERIFY2(r.exitCode == 3, qPrintable(message(r)));
    QVERIFY2(r.err.contains(expected.toUtf8()), qPrintable(message(r)));
    QVERIFY2(!r.out.contains("settling time") || r.out.contains("not settled"), qPrintable(message(r)));
    // The trace up to the fall is kept, every value finite.
    const QByteArray trace = hsmc::test::fileBytes(csv);
    QVERIFY(trace.count('\n') > 2);
    QVERIFY(!trace.contains("nan") && !trace.contains("inf"));
}

void TestFaultsCli::theLabsExportRefusesAnOverBudgetRunAndStopsAtAFall()
{
#ifndef HSMC_LAB_PATH
    QSKIP("the lab is not built (HSMC_BUILD_GUI=OFF)");
#else
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("dashboard.png"));
    QVERIFY(hsmc::test::putFile(png, kOld));
    auto lab = [](const QStringList& args) {
        const hsmc::test::CliResult c = hsmc::test::runProgram(QStringLiteral(HSMC_LAB_PATH), args);
        Result r;
        r.exitCode = c.exitCode;
        r.out = c.out;
        r.err = c.err;
        return r;
    };
    // Ts = 1 ns for 5 s is 5·10⁹ + 1 samples per controller: refused before it runs, the old file kept.
    const QString tiny = presetWith(dir, "tiny-ts.json", "\"ts\": 0.001", "\"ts\": 1e-9");
    Result r = lab({"--preset", tiny, "--export", png});
    QVERIFY2(r.exitCode == 2 && r.err.contains("--export") && r.err.contains("budget"), qPrintable(message(r)));
    QCOMPARE(hsmc::test::fileBytes(png), kOld);
    // A plant that falls stops the headless run: the dashboard up to the fall, exit 3.
    const QString fall = presetWith(dir, "fall.json", "\"lambda\": [1.826]", "\"lambda\": [1.92]");
    r = lab({"--preset", fall, "--export", png});
    QVERIFY2(r.exitCode == 3 && r.err.contains("stopped early") && r.err.contains("fell"), qPrintable(message(r)));
    QVERIFY(hsmc::test::fileBytes(png).startsWith("\x89PNG"));
#endif
}

QTEST_GUILESS_MAIN(TestFaultsCli)
#include "tst_faults_cli.moc"
