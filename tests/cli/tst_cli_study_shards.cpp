// SPDX-License-Identifier: MIT
// hsmc-cli study --shard K/N and study merge, the real executable through QProcess: a 6×5 study
// run as N = 1, 3 and 4 shards (in a shuffled order) merges into files byte-identical to the study
// run whole; each shard holds the cells i with i % N == K; a missing or duplicated shard is named
// and nothing is written; shards of two studies are never mixed; a bad --shard writes nothing.
#include "CliRun.h"
#include "TestFiles.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <set>

#include <signal.h>

using hsmc::test::readFile;
using hsmc::test::runCli;
using hsmc::test::writeFile;

namespace {

// A 6×5 grid study of the paper's Pendubot case (30 cells), 1 s runs; `to` changes the study.
QByteArray study(double to = 6.5)
{
    return R"({"schema": "hsmc-lab-study", "schema_version": 1, "name": "shards", "base": "pendubot-paper-k1-0.01.json",
               "duration": 1, "success": {"settle_within": 1}, "seed_per_cell": true,
               "grid": {"axes": [{"name": "c1", "from": 5, "to": )" +
           QByteArray::number(to) + R"(, "points": 6}, {"name": "k", "from": 2, "to": 4, "points": 5}]}})";
}

constexpr int kCells = 30;

QStringList filesIn(const QString& dir)
{
    return QDir(dir).entryList(QDir::Files, QDir::Name);
}

// The cell indices of a shard file's rows (after its first line and the header).
std::vector<int> cellsOf(const QString& shardFile)
{
    std::vector<int> cells;
    const QList<QByteArray> lines = readFile(shardFile).split('\n');
    for (qsizetype i = 2; i < lines.size(); ++i)
        if (!lines[i].isEmpty()) cells.push_back(lines[i].left(lines[i].indexOf(',')).toInt());
    return cells;
}

QString shardFile(const QString& dir, int k, int n)
{
    return QStringLiteral("%1/shards/shard-%2-of-%3.csv").arg(dir).arg(k).arg(n);
}

}  // namespace

class TestCliStudyShards : public QObject {
    Q_OBJECT
private slots:
    void shardsMergeToTheWholeStudy_data();
    void shardsMergeToTheWholeStudy();
    void interruptedShardResumes();
    void missingShardIsNamed();
    void duplicatedShardIsNamed();
    void twoStudiesAreNotMixed();
    void badShardOption_data();
    void badShardOption();
};

void TestCliStudyShards::shardsMergeToTheWholeStudy_data()
{
    QTest::addColumn<int>("n");
    QTest::addColumn<QList<int>>("order");
    QTest::newRow("1 shard") << 1 << QList<int>{0};
    QTest::newRow("3 shards") << 3 << QList<int>{2, 0, 1};
    QTest::newRow("4 shards") << 4 << QList<int>{3, 1, 0, 2};
}

void TestCliStudyShards::shardsMergeToTheWholeStudy()
{
    QFETCH(int, n);
    QFETCH(QList<int>, order);
    QTemporaryDir dir;
    const QString spec = writeFile(dir, "s.json", study());
    const QString whole = dir.filePath("whole");
    const auto w = runCli({"study", spec, "--out", whole});
    QVERIFY2(w.exitCode == 0, w.err.constData());

    const QString out = dir.filePath("sharded");
    std::multiset<int> seen;
    for (qsizetype i = 0; i < order.size(); ++i) {
        const int k = order[i];
        const auto before = runCli({"study", spec, "--missing-shards", QString::number(n), "--out", out});
        QCOMPARE(before.exitCode, 0);
        // The shards not yet run, in increasing order.
        QStringList expected;
        for (int j = 0; j < n; ++j)
            if (!order.mid(0, i).contains(j)) expected << QString::number(j);
        QCOMPARE(before.out, (expected.join(',') + '\n').toUtf8());

        const auto r = runCli({"study", spec, "--shard", QStringLiteral("%1/%2").arg(k).arg(n), "--out", out});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(!QFileInfo::exists(QStringLiteral("%1/shards/shard-%2-of-%3.partial.csv").arg(out).arg(k).arg(n)));
        // Shard K of N holds the cells K, K + N, K + 2N, … below 30.
        std::vector<int> wanted;
        for (int c = k; c < kCells; c += n) wanted.push_back(c);
        QCOMPARE(cellsOf(shardFile(out, k, n)), wanted);
        for (const int c : wanted) seen.insert(c);
        QVERIFY(!QFileInfo::exists(out + "/runs.csv"));  // nothing merged yet
    }
    QCOMPARE(seen.size(), std::size_t{kCells});
    QCOMPARE(std::set<int>(seen.begin(), seen.end()).size(), std::size_t{kCells});
    const auto done = runCli({"study", spec, "--missing-shards", QString::number(n), "--out", out});
    QCOMPARE(done.out, QByteArray("\n"));

    const auto m = runCli({"study", "merge", out, "--out", out});
    QVERIFY2(m.exitCode == 0, m.err.constData());
    const QStringList files = filesIn(whole);
    QCOMPARE(filesIn(out), files);
    QVERIFY(files.contains("runs.csv") && files.contains("summary.json") && files.contains("map-success.png"));
    for (const QString& f : files)
        QVERIFY2(readFile(whole + '/' + f) == readFile(out + '/' + f), qPrintable(f + " differs"));

    // Merged into another folder: the same files again.
    const QString other = dir.filePath("other");
    QCOMPARE(runCli({"study", "merge", out, "--out", other}).exitCode, 0);
    QCOMPARE(filesIn(other), files);
    for (const QString& f : files) QVERIFY2(readFile(whole + '/' + f) == readFile(other + '/' + f), qPrintable(f));
}

void TestCliStudyShards::interruptedShardResumes()
{
    QTemporaryDir dir;
    // Shard 1 of 2 of a 32 × 32 study on one thread: 512 cells, long enough to be stopped midway.
    const QString spec = writeFile(
        dir, "s.json",
        R"({"schema": "hsmc-lab-study", "schema_version": 1, "name": "big", "base": "pendubot-paper-k1-0.01.json",
            "duration": 2, "success": {"settle_within": 2}, "seed_per_cell": true,
            "grid": {"axes": [{"name": "x0.1", "from": -0.2, "to": 0.2, "points": 32},
                              {"name": "x0.3", "from": -0.2, "to": 0.2, "points": 32}]}})");
    const QString out = dir.filePath("out");
    const QString partial = out + "/shards/shard-1-of-2.partial.csv";
    const QStringList args{"study", spec, "--shard", "1/2", "--out", out, "--threads", "1"};
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(HSMC_CLI_PATH), args);
    QVERIFY(p.waitForStarted());
    QTRY_VERIFY_WITH_TIMEOUT(readFile(partial).count('\n') > 10, 60'000);
    QCOMPARE(::kill(static_cast<pid_t>(p.processId()), SIGINT), 0);
    QVERIFY(p.waitForFinished(60'000));
    QCOMPARE(p.exitCode(), 130);
    QVERIFY(!QFileInfo::exists(shardFile(out, 1, 2)));  // no shard file for an incomplete shard
    const qsizetype kept = readFile(partial).count('\n') - 2;
    QVERIFY(kept > 0 && kept < 512);

    const auto again = runCli(args);
    QVERIFY2(again.exitCode == 0, again.err.constData());
    QVERIFY(again.err.contains("resuming"));
    QVERIFY(!QFileInfo::exists(partial));
    const QString fresh = dir.filePath("fresh");
    QCOMPARE(runCli({"study", spec, "--shard", "1/2", "--out", fresh, "--threads", "2"}).exitCode, 0);
    QVERIFY(!readFile(shardFile(out, 1, 2)).isEmpty());
    QCOMPARE(readFile(shardFile(out, 1, 2)), readFile(shardFile(fresh, 1, 2)));
    std::vector<int> odd;
    for (int c = 1; c < 1024; c += 2) odd.push_back(c);
    QCOMPARE(cellsOf(shardFile(out, 1, 2)), odd);
}

void TestCliStudyShards::missingShardIsNamed()
{
    QTemporaryDir dir;
    const QString spec = writeFile(dir, "s.json", study());
    const QString out = dir.filePath("out");
    for (const char* k : {"0/4", "2/4"}) QCOMPARE(runCli({"study", spec, "--shard", k, "--out", out}).exitCode, 0);
    const QStringList before = filesIn(out);
    const auto m = runCli({"study", "merge", out, "--out", out});
    QCOMPARE(m.exitCode, 2);
    QVERIFY2(m.err.contains("missing shards: 1, 3 of 4"), m.err.constData());
    QCOMPARE(filesIn(out), before);  // study.json only: no runs.csv, no summary
    QCOMPARE(before, QStringList{"study.json"});
    const auto elsewhere = runCli({"study", "merge", out, "--out", dir.filePath("merged")});
    QCOMPARE(elsewhere.exitCode, 2);
    QVERIFY(!QFileInfo::exists(dir.filePath("merged")));
    QCOMPARE(runCli({"study", spec, "--missing-shards", "4", "--out", out}).out, QByteArray("1,3\n"));
}

void TestCliStudyShards::duplicatedShardIsNamed()
{
    QTemporaryDir dir;
    const QString spec = writeFile(dir, "s.json", study());
    const QString a = dir.filePath("a"), b = dir.filePath("b");
    for (const char* k : {"0/3", "1/3", "2/3"}) QCOMPARE(runCli({"study", spec, "--shard", k, "--out", a}).exitCode, 0);
    // Another run of shard 1 into a second folder: a copy the merge must not take twice.
    QCOMPARE(runCli({"study", spec, "--shard", "1/3", "--out", b}).exitCode, 0);
    const auto m = runCli({"study", "merge", a, b, "--out", dir.filePath("merged")});
    QCOMPARE(m.exitCode, 2);
    QVERIFY2(m.err.contains("duplicated shards: 1 of 3"), m.err.constData());
    QVERIFY2(m.err.contains(QFileInfo(shardFile(a, 1, 3)).canonicalFilePath().toUtf8()) &&
                 m.err.contains(QFileInfo(shardFile(b, 1, 3)).canonicalFilePath().toUtf8()),
             m.err.constData());
    QVERIFY(!m.err.contains("missing"));
    QVERIFY(!QFileInfo::exists(dir.filePath("merged")));
    // The same folder named twice holds each shard once.
    QCOMPARE(runCli({"study", "merge", a, a, "--out", a}).exitCode, 0);
}

void TestCliStudyShards::twoStudiesAreNotMixed()
{
    QTemporaryDir dir;
    const QString one = writeFile(dir, "one.json", study(6.5));
    const QString two = writeFile(dir, "two.json", study(7.0));
    const QString a = dir.filePath("a"), b = dir.filePath("b");
    QCOMPARE(runCli({"study", one, "--shard", "0/2", "--out", a}).exitCode, 0);
    QCOMPARE(runCli({"study", two, "--shard", "1/2", "--out", b}).exitCode, 0);
    const auto m = runCli({"study", "merge", a, b, "--out", dir.filePath("merged")});
    QCOMPARE(m.exitCode, 2);
    QVERIFY2(m.err.contains("2 different studies"), m.err.constData());
    QVERIFY(!QFileInfo::exists(dir.filePath("merged")));
    // Nor does a shard of another study run into a's folder.
    const QStringList before = filesIn(a + "/shards");
    const auto r = runCli({"study", two, "--shard", "1/2", "--out", a});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("different study"), r.err.constData());
    QCOMPARE(filesIn(a + "/shards"), before);
    // Shards of one study in different counts are not merged either.
    QCOMPARE(runCli({"study", one, "--shard", "1/3", "--out", a}).exitCode, 0);
    const auto counts = runCli({"study", "merge", a, "--out", a});
    QCOMPARE(counts.exitCode, 2);
    QVERIFY2(counts.err.contains("different numbers of shards"), counts.err.constData());
    QVERIFY(!QFileInfo::exists(a + "/runs.csv"));
}

void TestCliStudyShards::badShardOption_data()
{
    QTest::addColumn<QString>("shard");
    QTest::newRow("K = N") << "4/4";
    QTest::newRow("not K/N") << "x";
    QTest::newRow("negative K") << "-1/3";
    QTest::newRow("no shards") << "0/0";
    QTest::newRow("three parts") << "1/2/3";
}

void TestCliStudyShards::badShardOption()
{
    QFETCH(QString, shard);
    QTemporaryDir dir;
    const QString spec = writeFile(dir, "s.json", study());
    const auto r = runCli({"study", spec, "--shard", shard, "--out", dir.filePath("out")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--shard"), r.err.constData());
    QVERIFY(!QFileInfo::exists(dir.filePath("out")));
}

QTEST_GUILESS_MAIN(TestCliStudyShards)
#include "tst_cli_study_shards.moc"
