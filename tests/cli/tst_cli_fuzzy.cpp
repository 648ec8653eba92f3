// SPDX-License-Identifier: MIT
// `hsmc-cli fuzzy export / import` end to end, the real executable through QProcess: a preset's
// fuzzy gain leaves as a file and comes back with the preset's values (the paper-like preset:
// k1 = 5, S_scale = 0.001); options set every parameter; a file without the lab's structure is
// refused with exit code 2 and the line; bad options write nothing; an unwritable --out is exit 1.
#include "CliRun.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

using Result = hsmc::test::CliResult;

Result runCli(const QStringList& args)
{
    return hsmc::test::runCli(args, 60'000);
}

bool writeFile(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

}  // namespace

class TestCliFuzzy : public QObject {
    Q_OBJECT
private slots:
    void presetOutAndBack_data();
    void presetOutAndBack();
    void optionsSetEveryParameter();
    void refusedFileIsExit2();
    void badOptionsWriteNothing_data();
    void badOptionsWriteNothing();
    void unwritableOutIsExit1();
    void helpNamesTheCommand();
};

void TestCliFuzzy::presetOutAndBack_data()
{
    QTest::addColumn<QString>("name");
    QTest::newRow("fis") << QStringLiteral("g.fis");
    QTest::newRow("fll") << QStringLiteral("g.fll");
}

void TestCliFuzzy::presetOutAndBack()
{
    QFETCH(QString, name);
    QTemporaryDir dir;
    const QString out = dir.filePath(name);
    Result r = runCli({"fuzzy", "export", "--preset", ":/presets/pendubot-paper-like-k1-5.json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(QFile::exists(out));
    r = runCli({"fuzzy", "import", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    // The paper-like settings, and Table 1's sets.
    QVERIFY2(r.out.contains("\nk1       5\n"), r.out.constData());
    QVERIFY2(r.out.contains("\ns_scale  0.001\n"), r.out.constData());
    QVERIFY2(r.out.contains("\np2       -0.667\n"), r.out.constData());
    QVERIFY2(r.out.contains("\ny7       1\n"), r.out.constData());
}

void TestCliFuzzy::optionsSetEveryParameter()
{
    QTemporaryDir dir;
    Result r =
        runCli({"fuzzy", "export", "--k1", "2.5", "--s-scale", "0.37", "--peaks", "-1.2,-0.8,-0.25,0.1,0.3,0.75,1.1",
                "--centres", "1.3,0.9,0.2,0.05,0.4,0.6,1.5", "--format", "fis", "--out", "-"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.out.startsWith("[System]\n"), r.out.constData());
    QVERIFY2(r.out.contains("\nRange=[-0.37 0.37]\n") && r.out.contains("\nRange=[0 2.5]\n"), r.out.constData());
    const QString file = dir.filePath("from-stdout.fis");
    QVERIFY(writeFile(file, r.out));
    r = runCli({"fuzzy", "import", file});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.out.contains("--gains k1=2.5,s_scale=0.37,p1=-1.2,p2=-0.8,p3=-0.25,p4=0.1,p5=0.3,p6=0.75,p7=1.1,"
                            "y1=1.3,y2=0.9,y3=0.2,y4=0.05,y5=0.4,y6=0.6,y7=1.5\n"),
             r.out.constData());
    // --gains after the defaults, one name at a time.
    r = runCli({"fuzzy", "export", "--gains", "k1=0.5,y4=0.25", "--out", "-", "--format", "fll"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.out.contains("  range: 0 0.5\n") && r.out.contains("  term: D Constant 0.125\n"), r.out.constData());
}

void TestCliFuzzy::refusedFileIsExit2()
{
    QTemporaryDir dir;
    const QString file = dir.filePath("mamdani.fis");
    QVERIFY(writeFile(file,
                      "[System]\nName='tip'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\nNumRules=0\n"
                      "DefuzzMethod='centroid'\n"));
    const Result r = runCli({"fuzzy", "import", file});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("mamdani.fis: line 7: defuzzifier 'centroid' of a Mamdani system is not centre-average"),
             r.err.constData());
    QVERIFY(r.out.isEmpty());
}

void TestCliFuzzy::badOptionsWriteNothing_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QByteArray>("why");
    QTest::newRow("no --out") << QStringList{} << QByteArray("--out is required");
    QTest::newRow("unknown format") << QStringList{"--format", "fcl", "--out", "OUT"}
                                    << QByteArray("'fcl' is not fis or fll");
    QTest::newRow("no suffix, no format") << QStringList{"--out", "OUT.txt"} << QByteArray("--format is required");
    QTest::newRow("six peaks") << QStringList{"--peaks", "-1,-0.5,0,0.5,1,2", "--out", "OUT.fis"}
                               << QByteArray("--peaks: give 7 numbers");
    QTest::newRow("unordered peaks") << QStringList{"--peaks", "-1,-0.5,0.2,0,0.5,1,2", "--out", "OUT.fis"}
                                     << QByteArray("--peaks: fuzzy peaks must increase");
    QTest::newRow("k1 zero") << QStringList{"--k1", "0", "--out", "OUT.fis"}
                             << QByteArray("k1 must be a finite number > 0");
    QTest::newRow("not a fuzzy gain") << QStringList{"--gains", "c1=3", "--out", "OUT.fll"}
                                      << QByteArray("'c1' is not a parameter of the fuzzy gain");
    QTest::newRow("no such preset") << QStringList{"--preset", "/nonexistent/p.json", "--out", "OUT.fis"}
                                    << QByteArray("--preset /nonexistent/p.json");
}

void TestCliFuzzy::badOptionsWriteNothing()
{
    QFETCH(QStringList, args);
    QFETCH(QByteArray, why);
    QTemporaryDir dir;
    for (QString& a : args) a.replace("OUT", dir.filePath("g"));
    const Result r = runCli(QStringList{"fuzzy", "export"} + args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(why), r.err.constData());
    QVERIFY(QDir(dir.path()).isEmpty());
}

void TestCliFuzzy::unwritableOutIsExit1()
{
    QTemporaryDir dir;
    const QString plain = dir.filePath("plain");
    QVERIFY(writeFile(plain, "x"));
    const Result r = runCli({"fuzzy", "export", "--out", plain + "/g.fis"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("plain/g.fis"), r.err.constData());
}

void TestCliFuzzy::helpNamesTheCommand()
{
    Result r = runCli({"--help"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("  fuzzy "), r.out.constData());
    r = runCli({"fuzzy", "--help"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("hsmc-cli fuzzy export") && r.out.contains("hsmc-cli fuzzy import"), r.out.constData());
    for (const char* outside : {"SPEC", "../shared", "seed-paper"}) QVERIFY(!r.out.contains(outside));
    r = runCli({"fuzzy", "frobnicate"});
    QCOMPARE(r.exitCode, 2);
}

QTEST_GUILESS_MAIN(TestCliFuzzy)
#include "tst_cli_fuzzy.moc"
