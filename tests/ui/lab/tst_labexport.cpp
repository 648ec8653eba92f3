// SPDX-License-Identifier: MIT
// hsmc-lab --export: the headless dashboard export, through the real executable.
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {
struct Result {
    int exitCode = -1;
    QByteArray err;
};
Result runLab(const QStringList& args)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));  // headless by definition: must not need a display
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(HSMC_LAB_PATH), args);
    Result r;
    if (!p.waitForFinished(120'000)) return r;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.err = p.readAllStandardError();
    return r;
}
QByteArray head(const QString& path, int n)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.read(n) : QByteArray();
}
}  // namespace

class TestLabExport : public QObject {
    Q_OBJECT
private slots:
    void exportsEachFormat_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::addColumn<QString>("suffix");
        QTest::newRow("pendubot png") << "pendubot"
                                      << "png";
        QTest::newRow("pendubot svg") << "pendubot"
                                      << "svg";
        QTest::newRow("cart pdf") << "cart-double-pendulum"
                                  << "pdf";
    }
    void exportsEachFormat()
    {
        QFETCH(QString, plant);
        QFETCH(QString, suffix);
        QTemporaryDir dir;
        const QString out = dir.filePath("dashboard." + suffix);
        const Result r = runLab({"--plant", plant, "--duration", "1", "--export", out, "--export-size", "1200x800"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(QFile::exists(out));
        if (suffix == "png") {
            const QImage img(out);
            QCOMPARE(img.size(), QSize(1200, 800));
            // Not a blank page: the HRSMC blue (#1f77b4) of the curves is somewhere in it.
            bool blue = false;
            for (int y = 0; y < img.height() && !blue; y += 2)
                for (int x = 0; x < img.width() && !blue; x += 2)
                    blue = img.pixelColor(x, y) == QColor(0x1f, 0x77, 0xb4);
            QVERIFY(blue);
        } else if (suffix == "svg") {
            const QByteArray h = head(out, 200);
            QVERIFY2(h.startsWith("<?xml") || h.startsWith("<svg"), h.constData());
        } else {
            QCOMPARE(head(out, 5), QByteArray("%PDF-"));
            QVERIFY(QFile(out).size() > 1024);
        }
    }
    void refusesBadOptions_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("unknown format") << QStringList{"--export", "x.jpg"};
        QTest::newRow("tiny size") << QStringList{"--export", "x.png", "--export-size", "10x10"};
        QTest::newRow("bad size") << QStringList{"--export", "x.png", "--export-size", "wide"};
        QTest::newRow("bad duration") << QStringList{"--export", "x.png", "--duration", "-1"};
        QTest::newRow("bad dpi") << QStringList{"--export", "x.png", "--dpi", "5"};
    }
    void refusesBadOptions()
    {
        QFETCH(QStringList, args);
        QTemporaryDir dir;
        for (QString& a : args)
            if (a.startsWith("x.")) a = dir.filePath(a);
        const Result r = runLab(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("hsmc-lab:"));
        QVERIFY(QDir(dir.path()).isEmpty());
    }
    void unwritableTargetFails()
    {
        QTemporaryDir dir;
        QFile blocker(dir.filePath("file"));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        const Result r = runLab({"--duration", "0.2", "--export", dir.filePath("file/dashboard.png")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("could not export"));
    }
};

QTEST_GUILESS_MAIN(TestLabExport)
#include "tst_labexport.moc"
