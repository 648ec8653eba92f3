// SPDX-License-Identifier: MIT
// hsmc-cli run replays kicks (core/sim/KickPulse.h) from a preset's events and from --kick: bit
// for bit on every run, and a push cannot change the past — the rows before it are the un-kicked
// run's, the first state after it (row k + 1) differs.
#include "CsvFile.h"
#include "io/Csv.h"

#include "CliRun.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <fstream>

using hsmc::test::readTable;

namespace {

using hsmc::test::runCli;

QByteArray bytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The built-in Pendubot preset with events instead of none.
QString presetWith(const QTemporaryDir& dir, const QByteArray& events)
{
    QFile builtin(HSMC_PRESETS_DIR "/pendubot-paper-k1-5.json");
    if (!builtin.open(QIODevice::ReadOnly)) qFatal("no built-in preset");
    QByteArray text = builtin.readAll();
    if (!text.contains("\"events\": []")) qFatal("the built-in preset has events");
    text.replace("\"events\": []", "\"events\": [" + events + "]");
    const QString path = dir.filePath("kicked.json");
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size()) qFatal("cannot write the preset");
    return path;
}

}  // namespace

class TestCliKick : public QObject {
    Q_OBJECT
private slots:
    void presetKickReplaysBitForBit();
    void kickOptionIsThePresetsEvent();
    void badKicksAreRefused_data();
    void badKicksAreRefused();
};

void TestCliKick::presetKickReplaysBitForBit()
{
    QTemporaryDir dir;
    // 0.1 N·m on the Pendubot's joint 2 for 50 ms at t = 0.5 s (sample 500 at Ts = 1 ms).
    const QString preset = presetWith(dir, "\"@500 kick joint=1 size=0.1 duration=0.05\"");
    const QStringList common{"run", "--controller", "hrfsmc", "--duration", "1.5", "--preset"};
    for (const char* name : {"a.csv", "b.csv"})
        QCOMPARE(runCli(common + QStringList{preset, "--csv", dir.filePath(name)}).exitCode, 0);
    QCOMPARE(
        runCli(common + QStringList{":/presets/pendubot-paper-k1-5.json", "--csv", dir.filePath("n.csv")}).exitCode, 0);
    const QByteArray a = bytes(dir.filePath("a.csv"));
    QVERIFY(a.size() > 1000);
    QVERIFY(a == bytes(dir.filePath("b.csv")));  // deterministic: the same bytes twice

    const auto kicked = readTable(dir.filePath("a.csv"));
    const auto plain = readTable(dir.filePath("n.csv"));
    QCOMPARE(kicked.rows.size(), std::size_t{1501});
    QCOMPARE(plain.rows.size(), kicked.rows.size());
    for (std::size_t k = 0; k <= 500; ++k) QVERIFY2(kicked.rows[k] == plain.rows[k], qPrintable(QString::number(k)));
    QVERIFY(kicked.rows[501] != plain.rows[501]);
    // The push is on joint 2, yet link 1's rate (x2) moves at once too: it enters through M⁻¹.
    QVERIFY(kicked.rows[501][2] != plain.rows[501][2]);
    QVERIFY(kicked.rows[501][4] != plain.rows[501][4]);
}

void TestCliKick::kickOptionIsThePresetsEvent()
{
    QTemporaryDir dir;
    const QString preset = presetWith(dir, "\"@500 kick joint=1 size=0.1 duration=0.05\"");
    const QStringList common{"run", "--controller", "hrsmc", "--duration", "1", "--preset"};
    QCOMPARE(runCli(common + QStringList{preset, "--csv", dir.filePath("p.csv")}).exitCode, 0);
    const auto r = runCli(common + QStringList{":/presets/pendubot-paper-k1-5.json", "--kick", "0.5:joint2:0.1",
                                               "--csv", dir.filePath("o.csv")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(bytes(dir.filePath("p.csv")) == bytes(dir.filePath("o.csv")));
}

void TestCliKick::badKicksAreRefused_data()
{
    QTest::addColumn<QString>("kick");
    QTest::addColumn<QString>("says");
    QTest::newRow("no such joint") << "0.5:cart:1"
                                   << "no joint 'cart' (joint1, joint2)";
    QTest::newRow("after the run") << "7:joint1:1"
                                   << "within the run";
    QTest::newRow("not a size") << "0.5:joint1:big"
                                << "must be numbers";
    QTest::newRow("zero duration") << "0.5:joint1:1:0"
                                   << "duration=0";
    QTest::newRow("too long") << "0.5:joint1:1:60"
                              << "duration=60";
    QTest::newRow("two parts") << "0.5:joint1"
                               << "TIME:JOINT:SIZE";
}

void TestCliKick::badKicksAreRefused()
{
    QFETCH(QString, kick);
    QFETCH(QString, says);
    QTemporaryDir dir;
    const QString csv = dir.filePath("never.csv");
    const auto r = runCli({"run", "--plant", "pendubot", "--controller", "hrsmc", "--kick", kick, "--csv", csv});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(("--kick " + kick).toUtf8()) && r.err.contains(says.toUtf8()), r.err.constData());
    QVERIFY(!QFile::exists(csv));
}

QTEST_GUILESS_MAIN(TestCliKick)
#include "tst_cli_kick.moc"
