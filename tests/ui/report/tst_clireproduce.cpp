// SPDX-License-Identifier: MIT
// `hsmc-cli reproduce` end to end (the real executable through QProcess): the structured
// progress on standard error (text and JSON lines), the exit codes 0 / 1 / 2.
#include "CliRun.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

namespace {

using Result = hsmc::test::CliResult;

Result runCli(const QStringList& args)
{
    return hsmc::test::runCli(args, 300'000);
}

// The lines of standard error that are not the platform's own chatter.
QList<QByteArray> ourLines(const QByteArray& err)
{
    QList<QByteArray> lines;
    for (const QByteArray& l : err.split('\n'))
        if (!l.isEmpty() && !l.startsWith("QStandardPaths:")) lines << l;
    return lines;
}

const QStringList kSmall{"--duration-scale", "0.05", "--width", "300", "--height", "200", "--no-svg"};

}  // namespace

class TestCliReproduce : public QObject {
    Q_OBJECT
private slots:
    void jsonProgressEndsWithTheOutcome()
    {
        QTemporaryDir tmp;
        const QString out = tmp.filePath("out");
        const auto r = runCli(QStringList{"reproduce", "--out", out, "--progress", "json"} + kSmall);
        QCOMPARE(r.exitCode, 0);
        const auto lines = ourLines(r.err);
        QVERIFY(lines.size() > 2);
        int last = 0, total = -1;
        for (qsizetype i = 0; i + 1 < lines.size(); ++i) {
            QJsonParseError e;
            const QJsonObject o = QJsonDocument::fromJson(lines[i], &e).object();
            QVERIFY2(e.error == QJsonParseError::NoError, lines[i].constData());
            QCOMPARE(o.value("done").toInt(), last + 1);
            last = o.value("done").toInt();
            if (total < 0) total = o.value("total").toInt();
            QCOMPARE(o.value("total").toInt(), total);
            QVERIFY(!o.value("what").toString().isEmpty());
        }
        QCOMPARE(last, total);
        QCOMPARE(total,
                 8 + 40 + 240 + 8 + 32 + 1 + 1);  // simulations drawn and judged, traces, figures, claims.json, report
        const QJsonObject end = QJsonDocument::fromJson(lines.last()).object();
        QCOMPARE(end.value("status").toString(), QString("succeeded"));
        QCOMPARE(end.value("out").toString(), out);
        QCOMPARE(end.value("report").toString(), QDir(out).filePath("report.md"));
        QVERIFY(QFile::exists(end.value("report").toString()));
        QVERIFY(r.out.contains("wrote 43 files"));  // 8 traces, 32 PNGs, claims.json, report.md, report.html
        QCOMPARE(end.value("claims").toString(), QDir(out).filePath("claims.json"));
        QVERIFY(QFile::exists(end.value("claims").toString()));
    }

    void textProgressIsOneLinePerStep()
    {
        QTemporaryDir tmp;
        const auto r = runCli(QStringList{"reproduce", "--out", tmp.filePath("out")} + kSmall);
        QCOMPARE(r.exitCode, 0);
        static const QRegularExpression line(QStringLiteral(R"(^\[\s*(\d+)/(\d+)\] \S.*$)"));
        const auto lines = ourLines(r.err);
        QCOMPARE(lines.size(), 330);
        for (qsizetype i = 0; i < lines.size(); ++i) {
            const auto m = line.match(QString::fromUtf8(lines[i]));
            QVERIFY2(m.hasMatch(), lines[i].constData());
            QCOMPARE(m.captured(1).toInt(), int(i) + 1);
            QCOMPARE(m.captured(2).toInt(), 330);
        }
    }

    void quietPrintsNoProgress()
    {
        QTemporaryDir tmp;
        const auto r = runCli(QStringList{"reproduce", "--out", tmp.filePath("out"), "--quiet"} + kSmall);
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(ourLines(r.err).isEmpty(), r.err.constData());
    }

    void unwritableFolderExits1NamingIt()
    {
        QTemporaryDir tmp;
        QFile blocker(tmp.filePath("a-file"));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        const QString out = tmp.filePath("a-file/out");
        const auto r = runCli(QStringList{"reproduce", "--out", out, "--progress", "json"} + kSmall);
        QCOMPARE(r.exitCode, 1);
        const auto lines = ourLines(r.err);
        QVERIFY(!lines.isEmpty());
        QVERIFY2(r.err.contains(out.toUtf8()), r.err.constData());
        QCOMPARE(QJsonDocument::fromJson(lines.first()).object().value("status").toString(), QString("failed"));
    }

    void badOptionsExit2_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("unknown progress form") << QStringList{"--progress", "xml"};
        QTest::newRow("quiet with json") << QStringList{"--quiet", "--progress", "json"};
        QTest::newRow("zero scale") << QStringList{"--duration-scale", "0"};
        QTest::newRow("short and scale") << QStringList{"--short", "--duration-scale", "0.5"};
    }
    void badOptionsExit2()
    {
        QFETCH(QStringList, args);
        QTemporaryDir tmp;
        const QString out = tmp.filePath("out");
        const auto r = runCli(QStringList{"reproduce", "--out", out} + args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY(!QFileInfo::exists(out));
    }
};

QTEST_GUILESS_MAIN(TestCliReproduce)
#include "tst_clireproduce.moc"
