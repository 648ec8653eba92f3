// SPDX-License-Identifier: MIT
// hsmc::report::reproduce on shortened runs: every file is there and readable; the verdicts on
// hand-made metrics follow the stated criteria. No timing assertions.
#include "Reproduce.h"

#include "io/Csv.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

#include <cmath>
#include <limits>
#include <sstream>

using namespace hsmc;
using report::Outcome;

namespace {

core::Metrics metrics(double settleLink1, double settleLink2, double rmsU, double settleLast = NAN, int switches = 1000)
{
    core::Metrics m;
    m.states = std::isnan(settleLast) ? 4 : 6;  // the Pendubot's 4 states, or the cart's 6
    m.settlingTime.fill(std::numeric_limits<double>::quiet_NaN());
    m.settlingTime[0] = settleLink1;
    m.settlingTime[2] = settleLink2;
    if (!std::isnan(settleLast)) m.settlingTime[4] = settleLast;
    m.rmsULastSecond = rmsU;
    m.signChangesLastSecond = switches;
    return m;
}

// A table where every claim is met: Pendubot links 0.6 / 1.5 s, HRSMC faster, chattering gone
// with k1 = 0.01, k1 = 5 faster and chattering more; double pendulum 3.5 s.
report::SettingMetrics allMet()
{
    report::SettingMetrics s;
    s.pendubot.hrsmc = metrics(0.6, 1.4, 1.0);
    s.pendubot.hrfsmcK1Small = metrics(0.7, 1.6, 0.01, NAN, 80);
    s.pendubot.hrfsmcK1Large = metrics(0.5, 1.2, 2.0);
    s.cartDoublePendulum.hrsmc = metrics(3.0, 3.2, 1.0, 3.4);
    s.cartDoublePendulum.hrfsmcK1Small = metrics(3.1, 3.3, 0.02, 3.6, 3);
    s.cartDoublePendulum.hrfsmcK1Large = metrics(3.0, 3.1, 1.5, 3.3);
    return s;
}

}  // namespace

class TestReproduce : public QObject {
    Q_OBJECT

private slots:
    void verdictsAllMet()
    {
        const auto v = report::judgeClaims(allMet());
        QCOMPARE(v.size(), std::size_t{5});
        for (std::size_t i = 0; i < v.size(); ++i) {
            QCOMPARE(v[i].id, QString("C%1").arg(i + 1));
            QVERIFY2(v[i].outcome == Outcome::Reproduced, qPrintable(v[i].id + ": " + v[i].evidence));
            QVERIFY(!v[i].criterion.isEmpty());
        }
    }

    void verdictsNotMet_data()
    {
        QTest::addColumn<int>("claim");
        QTest::addColumn<int>("expected");
        QTest::addColumn<int>("change");
        // change: what to spoil in the all-met table
        QTest::newRow("C1 link 1 takes 2 s") << 0 << int(Outcome::NotReproduced) << 0;
        QTest::newRow("C2 HRSMC slower on the Pendubot only") << 1 << int(Outcome::Partly) << 1;
        QTest::newRow("C3 chattering 6 % on both plants") << 2 << int(Outcome::NotReproduced) << 2;
        QTest::newRow("C3 chattering 4.9 % (just met)") << 2 << int(Outcome::Reproduced) << 3;
        QTest::newRow("C3 small but still switching on one plant") << 2 << int(Outcome::Partly) << 8;
        QTest::newRow("C4 k1 = 5 chatters less") << 3 << int(Outcome::Partly) << 4;
        QTest::newRow("C4 slower and chatters less") << 3 << int(Outcome::NotReproduced) << 5;
        QTest::newRow("C5 cart settles at 5.3 s for one") << 4 << int(Outcome::Partly) << 6;
        QTest::newRow("C5 never settles (NaN)") << 4 << int(Outcome::NotReproduced) << 7;
    }
    void verdictsNotMet()
    {
        QFETCH(int, claim);
        QFETCH(int, expected);
        QFETCH(int, change);
        auto s = allMet();
        auto& pb = s.pendubot;
        auto& dp = s.cartDoublePendulum;
        switch (change) {
            case 0:
                pb.hrsmc.settlingTime[0] = pb.hrfsmcK1Small.settlingTime[0] = 2.0;
                pb.hrsmc.settlingTime[2] = 2.5;
                break;
            case 1:
                pb.hrsmc.settlingTime[2] = 1.7;
                break;
            case 2:
                pb.hrfsmcK1Small.rmsULastSecond = 0.06;
                dp.hrfsmcK1Small.rmsULastSecond = 0.06;
                break;
            case 3:
                pb.hrfsmcK1Small.rmsULastSecond = 0.049;
                dp.hrfsmcK1Small.rmsULastSecond = 0.049;
                break;
            case 4:
                pb.hrfsmcK1Large.rmsULastSecond = 0.5;
                break;
            case 5:
                pb.hrfsmcK1Large.rmsULastSecond = 0.5;
                pb.hrfsmcK1Large.settlingTime[2] = 3.0;
                break;
            case 6:
                dp.hrfsmcK1Large.settlingTime[4] = 5.3;
                break;
            case 8:
                pb.hrfsmcK1Small.signChangesLastSecond = 900;
                break;
            case 7:
                for (auto* m : {&dp.hrsmc, &dp.hrfsmcK1Small, &dp.hrfsmcK1Large})
                    m->settlingTime.fill(std::numeric_limits<double>::quiet_NaN());
                break;
        }
        const auto v = report::judgeClaims(s);
        QCOMPARE(int(v[static_cast<std::size_t>(claim)].outcome), expected);
    }

    void writesEveryFile()
    {
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        report::ReproduceOptions o;
        o.outDir = tmp.filePath("out/nested");  // created on the way
        o.durationScale = 0.2;                  // Pendubot 1 s, double pendulum 1.2 s
        o.figureSize = {640, 300, 96.0};
        int calls = 0, lastDone = 0, lastTotal = 0;
        const auto r = report::reproduce(o, [&](int done, int total, const QString&) {
            ++calls;
            QVERIFY(done > lastDone);
            lastDone = done;
            lastTotal = total;
        });
        QVERIFY2(r.ok(), qPrintable(r.message));
        QVERIFY(calls > 0);
        QCOMPARE(lastDone, lastTotal);

        const QStringList expected = report::expectedFiles(o);
        QCOMPARE(expected.size(), 2 * (4 + 16 * 2) + 2);
        QCOMPARE(r.files, expected);
        const QDir out(o.outDir);
        for (const QString& f : expected) QVERIFY2(QFile::exists(out.filePath(f)), qPrintable(f));

        int pngs = 0, svgs = 0, csvs = 0;
        for (const QString& f : expected) {
            const QString path = out.filePath(f);
            if (f.endsWith(".png")) {
                ++pngs;
                QImage img(path);
                QVERIFY2(!img.isNull(), qPrintable(f));
                QCOMPARE(img.size(), QSize(640, 300));
                // Non-trivial: many colours, and the HRSMC blue is there.
                QSet<QRgb> colours;
                bool blue = false;
                for (int y = 0; y < img.height(); y += 2)
                    for (int x = 0; x < img.width(); x += 2) {
                        const QRgb c = img.pixel(x, y);
                        colours.insert(c);
                        blue = blue ||
                               (qAbs(qRed(c) - 0x1f) < 12 && qAbs(qGreen(c) - 0x77) < 12 && qAbs(qBlue(c) - 0xb4) < 12);
                    }
                QVERIFY2(colours.size() > 20, qPrintable(f));
                if (!f.contains("hrfsmc-k1")) QVERIFY2(blue, qPrintable(f + " has no HRSMC blue"));
            } else if (f.endsWith(".svg")) {
                ++svgs;
                QFile file(path);
                QVERIFY(file.open(QIODevice::ReadOnly));
                const QByteArray bytes = file.readAll();
                QVERIFY(bytes.contains("<svg"));
                QXmlStreamReader xml(bytes);
                while (!xml.atEnd()) xml.readNext();
                QVERIFY2(!xml.hasError(), qPrintable(f + ": " + xml.errorString()));
            } else if (f.endsWith(".csv")) {
                ++csvs;
                QFile file(path);
                QVERIFY(file.open(QIODevice::ReadOnly));
                std::istringstream in(file.readAll().toStdString());
                std::string error;
                const auto table = core::readCsv(in, error, {"controller"});
                QVERIFY2(table, error.c_str());
                // Rows t = 0, Ts, …, duration for both lanes (Ts = 1 ms).
                const double duration = f.contains("pendubot") ? 1.0 : 1.2;
                const auto perLane = static_cast<std::size_t>(std::llround(duration / 1e-3)) + 1;
                QCOMPARE(table->rows.size(), 2 * perLane);
            }
        }
        QCOMPARE(pngs, 32);
        QCOMPARE(svgs, 32);
        QCOMPARE(csvs, 8);

        QFile md(out.filePath("report.md"));
        QVERIFY(md.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(md.readAll());
        for (const char* setting : {"default", "paper-like"})
            for (int c = 1; c <= 5; ++c) {
                const QString tag = QString("- Verdict C%1 (%2): ").arg(c).arg(setting);
                QCOMPARE(text.count(tag), 1);
            }
        QCOMPARE(text.count("- Verdict C"), 10);
        QVERIFY(text.contains("hsmc-cli reproduce"));
        QVERIFY(text.contains("seed 1"));
        QCOMPARE(r.settings.size(), std::size_t{2});
        QFile html(out.filePath("report.html"));
        QVERIFY(html.open(QIODevice::ReadOnly));
        QVERIFY(html.readAll().contains("Verdict C5"));
    }

    void unwritableOutDirFailsCleanly()
    {
        QTemporaryDir tmp;
        QFile blocker(tmp.filePath("a-file"));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        report::ReproduceOptions o;
        o.outDir = tmp.filePath("a-file/out");  // a parent is a file: cannot be created, even as root
        o.durationScale = 0.01;
        const auto r = report::reproduce(o);
        QVERIFY(!r.ok());
        QVERIFY(r.error == report::ReproduceResult::Error::Io);
        QVERIFY2(r.message.contains("a-file"), qPrintable(r.message));
        QVERIFY(r.files.isEmpty());
    }

    void badOptionsAreRefused_data()
    {
        QTest::addColumn<double>("scale");
        QTest::addColumn<QString>("out");
        QTest::newRow("zero scale") << 0.0 << "x";
        QTest::newRow("negative scale") << -1.0 << "x";
        QTest::newRow("NaN scale") << double(NAN) << "x";
        QTest::newRow("no out dir") << 1.0 << "";
    }
    void badOptionsAreRefused()
    {
        QFETCH(double, scale);
        QFETCH(QString, out);
        report::ReproduceOptions o;
        o.outDir = out;
        o.durationScale = scale;
        const auto r = report::reproduce(o);
        QVERIFY(r.error == report::ReproduceResult::Error::BadOptions);
        QVERIFY(!r.message.isEmpty());
    }
};

QTEST_MAIN(TestReproduce)
#include "tst_reproduce.moc"
