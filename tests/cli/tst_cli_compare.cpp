// SPDX-License-Identifier: MIT
// `hsmc-cli compare` end to end through the real executable: every controller runs, the table's
// rows are what `hsmc-cli run` measures of the same scenario, bad input writes nothing, and the
// help's comparison page is what the command writes today.
#include "CliRun.h"
#include "TestFiles.h"
#include "control/ControllerKind.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <map>

namespace {

using hsmc::test::readFile;
using hsmc::test::runCli;

// The Markdown table rows of text that follow the first line starting with `after` (or of the
// whole text when after is empty): cells trimmed, the header and its rule dropped.
std::vector<QStringList> tableRows(const QString& text, const QString& after = {})
{
    QStringList lines = text.split('\n');
    qsizetype i = 0;
    if (!after.isEmpty()) {
        while (i < lines.size() && !lines[i].startsWith(after)) ++i;
        ++i;
    }
    while (i < lines.size() && !lines[i].startsWith('|')) ++i;
    std::vector<QStringList> rows;
    for (qsizetype k = i + 2; k < lines.size() && lines[k].startsWith('|'); ++k) {
        QStringList cells = lines[k].split('|');
        cells = cells.mid(1, cells.size() - 2);
        for (auto& c : cells) c = c.trimmed().remove('\\');
        rows.push_back(cells);
    }
    return rows;
}

// What `hsmc-cli run` prints of one controller on the plant's default case, as its text:
// settling, IAE of each position, peak |u|, ∫u², chattering, in the table's column order.
QStringList runMetrics(const QString& plant, const QString& controller, int states, int* exitCode)
{
    QTemporaryDir dir;
    const auto r = runCli({"run", "--plant", plant, "--controller", controller, "--csv", dir.filePath("t.csv")});
    *exitCode = r.exitCode;
    const QStringList lines = QString::fromUtf8(r.out).split('\n');
    QStringList out;
    auto after = [&](const QString& label) {
        for (const QString& l : lines)
            if (l.startsWith(label)) return l.mid(label.size()).trimmed().section(' ', 0, 0);
        return QString("(no line '%1')").arg(label);
    };
    const QString settling = after("settling time of the whole plant (positions)");
    out << (settling == "not" ? QStringLiteral("not settled") : settling);
    // The state table: one line per state after its header, the IAE last.
    qsizetype head = lines.indexOf(QRegularExpression("^state\\s.*IAE$"));
    for (int j = 0; j < states; j += 2) {
        const QString line = head >= 0 && head + 1 + j < lines.size() ? lines[head + 1 + j] : QString();
        out << line.split(' ', Qt::SkipEmptyParts).value(line.split(' ', Qt::SkipEmptyParts).size() - 1);
    }
    out << after("peak |u|") << after("integral of u^2") << after("chattering index (total variation of u per s)");
    return out;
}

QString idOf(const QString& displayName)
{
    for (const auto& k : hsmc::core::controllerKinds())
        if (QString::fromUtf8(k.displayName.data(), static_cast<qsizetype>(k.displayName.size())) == displayName)
            return QString::fromUtf8(k.id.data(), static_cast<qsizetype>(k.id.size()));
    return {};
}

QStringList knownDisplayNames()
{
    QStringList names;
    for (const auto& k : hsmc::core::controllerKinds())
        names << QString::fromUtf8(k.displayName.data(), static_cast<qsizetype>(k.displayName.size()));
    return names;
}

}  // namespace

class TestCliCompare : public QObject {
    Q_OBJECT
private slots:
    void runsEveryController();
    void rowsAreTheRunsMetrics_data();
    void rowsAreTheRunsMetrics();
    void fallingControllerIsARow();
    void unknownControllerWritesNothing();
    void unwritableOutputIsExit1();
    void helpPageIsTrue_data();
    void helpPageIsTrue();
};

void TestCliCompare::runsEveryController()
{
    QTemporaryDir dir;
    const QString out = dir.filePath("cmp");
    const auto r = runCli({"compare", "--plant", "pendubot", "--out", out, "--quiet"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(!r.err.contains("hsmc-cli:"), r.err.constData());
    const auto rows = tableRows(QString::fromUtf8(readFile(out + "/comparison.md")));
    QStringList names;
    for (const auto& row : rows) names << row.value(0);
    QCOMPARE(names, knownDisplayNames());
    // The CSV: a header and one line per controller, by id.
    const QStringList csv = QString::fromUtf8(readFile(out + "/comparison.csv")).trimmed().split('\n');
    QCOMPARE(csv.size(), static_cast<qsizetype>(hsmc::core::controllerKinds().size()) + 1);
    QVERIFY(csv[0].startsWith("controller,status,"));
    for (std::size_t i = 0; i < hsmc::core::controllerKinds().size(); ++i)
        QVERIFY2(csv[static_cast<qsizetype>(i + 1)].startsWith(
                     QString::fromUtf8(hsmc::core::controllerKinds()[i].id.data()) + ','),
                 qPrintable(csv[static_cast<qsizetype>(i + 1)]));
    // Figures of both Pendubot angles and of u, as PNG (its signature) and SVG.
    for (const QString base : {"comparison_x1", "comparison_x3", "comparison_u"}) {
        QVERIFY2(readFile(out + '/' + base + ".png").startsWith("\x89PNG\r\n\x1a\n"), qPrintable(base));
        QVERIFY2(readFile(out + '/' + base + ".svg").contains("<svg"), qPrintable(base));
    }
}

void TestCliCompare::rowsAreTheRunsMetrics_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<int>("states");
    QTest::newRow("pendubot") << "pendubot" << 4;
    QTest::newRow("cart double pendulum") << "cart-double-pendulum" << 6;
}

void TestCliCompare::rowsAreTheRunsMetrics()
{
    QFETCH(QString, plant);
    QFETCH(int, states);
    QTemporaryDir dir;
    const auto r = runCli(
        {"compare", "--plant", plant, "--controllers", "hrsmc,hrfsmc", "--out", dir.path(), "--no-svg", "--quiet"});
    QCOMPARE(r.exitCode, 0);
    const auto rows = tableRows(QString::fromUtf8(readFile(dir.filePath("comparison.md"))));
    QCOMPARE(rows.size(), std::size_t{2});
    for (const auto& row : rows) {
        int code = -1;
        const QStringList expected = runMetrics(plant, idOf(row.value(0)), states, &code);
        QCOMPARE(code, 0);
        // The paper's plants balance under the paper's controllers: nothing fell.
        QCOMPARE(row.last(), QStringLiteral("no"));
        QCOMPARE(row.mid(1, expected.size()), expected);
    }
}

void TestCliCompare::fallingControllerIsARow()
{
    // Both links 1.2 rad from upright: far outside where the paper's gains can catch the Pendubot.
    QTemporaryDir dir;
    QByteArray preset = readFile(QStringLiteral(HSMC_PRESETS_DIR "/pendubot-paper-k1-0.01.json"));
    QVERIFY(preset.contains("\"x0\": [0.1, 0.1, -0.1, -0.2]"));
    preset.replace("\"x0\": [0.1, 0.1, -0.1, -0.2]", "\"x0\": [1.2, 0, -1.2, 0]");
    const QString path = hsmc::test::writeFile(dir, "falls.json", preset);
    const auto run = runCli({"run", "--preset", path, "--controller", "hrsmc", "--csv", dir.filePath("t.csv")});
    QCOMPARE(run.exitCode, 3);  // the run command says it stopped
    const auto r = runCli({"compare", "--preset", path, "--controllers", "hrsmc,hrfsmc", "--out", dir.filePath("cmp"),
                           "--no-svg", "--quiet"});
    QCOMPARE(r.exitCode, 0);
    const auto rows = tableRows(QString::fromUtf8(readFile(dir.filePath("cmp/comparison.md"))));
    QCOMPARE(rows.size(), std::size_t{2});
    QVERIFY2(QRegularExpression("^(fell|diverged|law singular) at t = [0-9.]+ s$").match(rows[0].last()).hasMatch(),
             qPrintable(rows[0].last()));
    QCOMPARE(rows[0].value(1), QStringLiteral("not settled"));
}

void TestCliCompare::unknownControllerWritesNothing()
{
    QTemporaryDir dir;
    const QString out = dir.filePath("cmp");
    const auto r = runCli({"compare", "--controllers", "hrsmc,pid", "--out", out});
    QCOMPARE(r.exitCode, 2);
    const QString err = QString::fromUtf8(r.err);
    QVERIFY2(err.contains("'pid' is not a controller"), r.err.constData());
    for (const auto& k : hsmc::core::controllerKinds())
        QVERIFY2(err.contains(QString::fromUtf8(k.id.data())), r.err.constData());
    QVERIFY(!QFileInfo::exists(out));
    // An old page stays as it was.
    QVERIFY(QDir().mkpath(out));
    hsmc::test::writeFile(dir, "cmp/comparison.md", "old");
    QCOMPARE(runCli({"compare", "--controllers", "lqr2", "--out", out}).exitCode, 2);
    QCOMPARE(readFile(out + "/comparison.md"), QByteArray("old"));
    QCOMPARE(QDir(out).entryList(QDir::Files | QDir::Hidden).size(), 1);
}

void TestCliCompare::unwritableOutputIsExit1()
{
    QTemporaryDir dir;
    // comparison.md is a folder: it cannot be replaced; no half-written file is left beside it.
    QVERIFY(QDir().mkpath(dir.filePath("cmp/comparison.md")));
    const auto r = runCli({"compare", "--controllers", "hrsmc", "--out", dir.filePath("cmp"), "--quiet"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("comparison.md"), r.err.constData());
    QCOMPARE(QDir(dir.filePath("cmp")).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
             QStringList{"comparison.md"});
}

void TestCliCompare::helpPageIsTrue_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<int>("states");
    QTest::newRow("pendubot") << "pendubot" << 4;
    QTest::newRow("cart double pendulum") << "cart-double-pendulum" << 6;
}

void TestCliCompare::helpPageIsTrue()
{
    // The page's table for a plant follows the line naming the command that made it.
    QFETCH(QString, plant);
    QFETCH(int, states);
    const QString page = QString::fromUtf8(readFile(QStringLiteral(HSMC_HELP_DIR "/comparison.md")));
    const QString marker = "Made by `hsmc-cli compare --plant " + plant + " ";
    QVERIFY2(page.contains(marker), qPrintable(marker));
    const auto rows = tableRows(page, marker);
    // Every controller the lab knows has its row (regenerate the page when one is added).
    QStringList names;
    for (const auto& row : rows) names << row.value(0);
    QCOMPARE(names, knownDisplayNames());
    // Each row is what `hsmc-cli run` measures of that controller on the plant's default case.
    for (const auto& row : rows) {
        int code = -1;
        const QStringList expected = runMetrics(plant, idOf(row.value(0)), states, &code);
        QCOMPARE(row.mid(1, expected.size()), expected);
        QCOMPARE(row.last() == "no", code == 0);
    }
    // And the table is the command's own, today.
    QTemporaryDir dir;
    QCOMPARE(runCli({"compare", "--plant", plant, "--out", dir.path(), "--no-svg", "--quiet"}).exitCode, 0);
    const auto fresh = tableRows(QString::fromUtf8(readFile(dir.filePath("comparison.md"))));
    QCOMPARE(rows, fresh);
}

QTEST_GUILESS_MAIN(TestCliCompare)
#include "tst_cli_compare.moc"
