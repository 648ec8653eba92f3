// SPDX-License-Identifier: MIT
// hsmc-lab's command line: LabCommandLine::parse on its own (options, ranges, refusals, Qt's own
// options), then the real executables with no display at all (env -u DISPLAY -u WAYLAND_DISPLAY
// -u QT_QPA_PLATFORM): --version, --help and bad input answer before a GUI application exists.
#include "LabCommandLine.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using hsmc::app::LabCommandLine;

namespace {

LabCommandLine parse(const QStringList& args)
{
    return LabCommandLine::parse(QStringList{QStringLiteral("/usr/bin/hsmc-lab")} + args);
}

struct Run {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

// The executable as a shell with no X server, no Wayland and no platform override runs it.
Run runHeadless(const QString& program, const QStringList& args)
{
    QProcess p;
    p.start(QStringLiteral("env"), QStringList{QStringLiteral("-u"), QStringLiteral("DISPLAY"), QStringLiteral("-u"),
                                               QStringLiteral("WAYLAND_DISPLAY"), QStringLiteral("-u"),
                                               QStringLiteral("QT_QPA_PLATFORM"), program} +
                                       args);
    Run r;
    if (!p.waitForFinished(120'000)) return r;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

}  // namespace

class TestLabCommandLine : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QCoreApplication::setApplicationVersion(QStringLiteral("9.8.7")); }

    void defaults()
    {
        const LabCommandLine r = parse({});
        QVERIFY(r.options);
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.isEmpty() && r.err.isEmpty());
        QVERIFY(r.options->presetPath.isEmpty());
        QVERIFY(r.options->plant.isEmpty());
        QVERIFY(!r.options->run && !r.options->presentation && !r.options->fresh);
        QVERIFY(!r.options->rate);  // unset: the restored session's rate stays
        QVERIFY(!r.options->exportTo);
    }

    void startOptions()
    {
        const LabCommandLine a = parse({"--run", "--rate", "0", "--presentation", "--fresh", "--plant", "pendubot"});
        QVERIFY2(a.options, qPrintable(a.err));
        QVERIFY(a.options->run && a.options->presentation && a.options->fresh);
        QCOMPARE(*a.options->rate, 0.0);
        QCOMPARE(a.options->plant, QStringLiteral("pendubot"));

        // The short forms, and the rate's bounds themselves.
        const LabCommandLine b = parse({"-r", "-p", "mine.json", "--rate", "10"});
        QVERIFY2(b.options, qPrintable(b.err));
        QVERIFY(b.options->run);
        QCOMPARE(b.options->presetPath, QStringLiteral("mine.json"));
        QCOMPARE(*b.options->rate, 10.0);
        const LabCommandLine c = parse({"--rate=0.1", "--plant", "cart-double-pendulum"});
        QVERIFY2(c.options, qPrintable(c.err));
        QCOMPARE(*c.options->rate, 0.1);
        QCOMPARE(c.options->plant, QStringLiteral("cart-double-pendulum"));
    }

    void exportOptions()
    {
        const LabCommandLine d = parse({"--export", "dash.pdf"});
        QVERIFY2(d.options && d.options->exportTo, qPrintable(d.err));
        QCOMPARE(d.options->exportTo->path, QStringLiteral("dash.pdf"));
        // The defaults the README and --help state: 1800x1200 px at 150 dpi, the scenario's duration.
        QCOMPARE(d.options->exportTo->width, 1800);
        QCOMPARE(d.options->exportTo->height, 1200);
        QCOMPARE(d.options->exportTo->dpi, 150);
        QVERIFY(!d.options->exportTo->duration);

        const LabCommandLine e = parse({"--export", "d.svg", "--export-size", "200x150", "--dpi", "1200", "--duration",
                                        "3600", "--plant", "pendubot"});
        QVERIFY2(e.options && e.options->exportTo, qPrintable(e.err));
        QCOMPARE(e.options->exportTo->width, 200);
        QCOMPARE(e.options->exportTo->height, 150);
        QCOMPARE(e.options->exportTo->dpi, 1200);
        QCOMPARE(*e.options->exportTo->duration, 3600.0);
    }

    // QApplication takes these from argv itself; the parse before it must let them through.
    void qtOptionsPassThrough()
    {
        const LabCommandLine r = parse({"-platform", "offscreen", "-style", "Fusion", "-reverse", "--qwindowtitle", "T",
                                        "-stylesheet=x.qss", "--run"});
        QVERIFY2(r.options, qPrintable(r.err));
        QVERIFY(r.options->run);
        QVERIFY(r.options->presetPath.isEmpty());  // "-platform" is not -p … latform
    }

    void refusals_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown option") << QStringList{"--bogus"} << "Unknown option 'bogus'.";
        QTest::newRow("missing value") << QStringList{"--rate"} << "Missing value after '--rate'.";
        QTest::newRow("stray argument") << QStringList{"file.json"} << "unexpected argument 'file.json'";
        QTest::newRow("rate too high") << QStringList{"--rate", "20"} << "--rate must be 0 or between 0.1 and 10";
        QTest::newRow("rate too low") << QStringList{"--rate", "0.05"} << "--rate must be 0 or between 0.1 and 10";
        QTest::newRow("rate negative") << QStringList{"--rate=-1"} << "--rate must be 0 or between 0.1 and 10";
        QTest::newRow("rate nan") << QStringList{"--rate", "nan"} << "--rate must be 0 or between 0.1 and 10";
        QTest::newRow("rate words") << QStringList{"--rate", "fast"} << "--rate must be 0 or between 0.1 and 10";
        QTest::newRow("unknown plant") << QStringList{"--plant", "moon"}
                                       << "--plant: 'moon' is not a plant the lab knows (known: pendubot, "
                                          "cart-double-pendulum, cart-pole, furuta-pendulum, cart-triple-pendulum)";
        QTest::newRow("preset and plant") << QStringList{"--preset", "a.json", "--plant", "pendubot"}
                                          << "--preset and --plant do not go together (a preset names its plant)";
        QTest::newRow("empty preset") << QStringList{"--preset="} << "--preset: the file name is empty";
        QTest::newRow("duration alone") << QStringList{"--duration", "2"} << "--duration applies only with --export";
        QTest::newRow("dpi alone") << QStringList{"--dpi", "100"} << "--dpi applies only with --export";
        QTest::newRow("size alone") << QStringList{"--export-size", "800x600"}
                                    << "--export-size applies only with --export";
        QTest::newRow("empty export") << QStringList{"--export="} << "--export: the file name is empty";
        QTest::newRow("tiny size") << QStringList{"--export", "x.png", "--export-size", "199x150"}
                                   << "--export-size must be WxH in pixels, 200x150 to 20000x20000";
        QTest::newRow("huge size") << QStringList{"--export", "x.png", "--export-size", "20001x800"}
                                   << "--export-size must be WxH in pixels, 200x150 to 20000x20000";
        QTest::newRow("size words") << QStringList{"--export", "x.png", "--export-size", "wide"}
                                    << "--export-size must be WxH in pixels, 200x150 to 20000x20000";
        QTest::newRow("dpi low") << QStringList{"--export", "x.png", "--dpi", "29"}
                                 << "--dpi must be a whole number from 30 to 1200";
        QTest::newRow("dpi fraction") << QStringList{"--export", "x.png", "--dpi", "150.5"}
                                      << "--dpi must be a whole number from 30 to 1200";
        QTest::newRow("duration zero") << QStringList{"--export", "x.png", "--duration", "0"}
                                       << "--duration must be a number of seconds in (0, 3600]";
        QTest::newRow("duration negative") << QStringList{"--export", "x.png", "--duration=-1"}
                                           << "--duration must be a number of seconds in (0, 3600]";
        QTest::newRow("duration over an hour") << QStringList{"--export", "x.png", "--duration", "3601"}
                                               << "--duration must be a number of seconds in (0, 3600]";
        QTest::newRow("duration inf") << QStringList{"--export", "x.png", "--duration", "inf"}
                                      << "--duration must be a number of seconds in (0, 3600]";
    }
    void theUnknownPlantMessageListsEveryPlant()
    {
        // The paper's two plants and the three the lab added after them, whatever else is registered.
        const LabCommandLine r = parse({"--plant", "moon"});
        for (const char* id :
             {"pendubot", "cart-double-pendulum", "cart-pole", "furuta-pendulum", "cart-triple-pendulum"})
            QVERIFY2(r.err.contains(QString::fromLatin1(id)), id);
    }

    void refusals()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const LabCommandLine r = parse(args);
        QVERIFY(!r.options);
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.out.isEmpty());  // usage goes to standard output only when asked for
        QCOMPARE(r.err, QStringLiteral("hsmc-lab: ") + message + QStringLiteral("\nTry 'hsmc-lab --help'.\n"));
    }

    void helpAndVersion()
    {
        for (const char* flag : {"--help", "-h"}) {
            const LabCommandLine h = parse({flag});
            QVERIFY(!h.options);
            QCOMPARE(h.exitCode, 0);
            QVERIFY(h.err.isEmpty());
            QVERIFY2(h.out.startsWith(QStringLiteral("Usage: hsmc-lab [--preset FILE | --plant ID]")),
                     qPrintable(h.out));
            for (const char* option : {"--preset <FILE>", "--plant <ID>", "--run", "--rate <R>", "--presentation",
                                       "--fresh", "--export <FILE>", "--export-size <WxH>", "--dpi <N>",
                                       "--duration <S>", "--version", "--help", "Exit status: 0"})
                QVERIFY2(h.out.contains(QLatin1String(option)), option);
            QVERIFY(!h.out.contains(QStringLiteral("--platform")));  // Qt's options only with --help-all
        }
        const LabCommandLine all = parse({"--help-all"});
        QCOMPARE(all.exitCode, 0);
        QVERIFY(all.out.contains(QStringLiteral("--platform <NAME>")));
        QVERIFY(all.out.contains(QStringLiteral("--style <STYLE>")));

        // The version is the application's, which main() sets from the CMake project version.
        for (const char* flag : {"--version", "-v"}) {
            const LabCommandLine v = parse({flag});
            QVERIFY(!v.options);
            QCOMPARE(v.exitCode, 0);
            QCOMPARE(v.out, QStringLiteral("hsmc-lab 9.8.7\n"));
            QVERIFY(v.err.isEmpty());
        }
        // A refusal wins over --help, as QCommandLineParser::process would have it.
        QCOMPARE(parse({"--help", "--bogus"}).exitCode, 2);
    }

    void cliVersionWithoutDisplay()
    {
        const Run r = runHeadless(QStringLiteral(HSMC_CLI_PATH), {"--version"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out, QByteArray("hsmc-cli " HSMC_EXPECTED_VERSION "\n"));
    }

#ifdef HSMC_LAB_PATH
    void labAnswersWithoutDisplay_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QByteArray>("out");  // the start of standard output
        QTest::addColumn<QByteArray>("err");  // the start of standard error
        QTest::newRow("--version") << QStringList{"--version"} << 0
                                   << QByteArray("hsmc-lab " HSMC_EXPECTED_VERSION "\n") << QByteArray();
        QTest::newRow("--help") << QStringList{"--help"} << 0 << QByteArray("Usage: hsmc-lab ") << QByteArray();
        QTest::newRow("Qt option first") << QStringList{"-platform", "xcb", "--version"} << 0
                                         << QByteArray("hsmc-lab " HSMC_EXPECTED_VERSION "\n") << QByteArray();
        QTest::newRow("unknown option") << QStringList{"--bogus"} << 2 << QByteArray()
                                        << QByteArray("hsmc-lab: Unknown option 'bogus'.\nTry 'hsmc-lab --help'.\n");
        QTest::newRow("bad rate") << QStringList{"--rate", "20"} << 2 << QByteArray()
                                  << QByteArray("hsmc-lab: --rate must be 0 or between 0.1 and 10\n");
        QTest::newRow("missing preset") << QStringList{"--preset", "/nonexistent/hsmc.json"} << 2 << QByteArray()
                                        << QByteArray("hsmc-lab: /nonexistent/hsmc.json: ");
        QTest::newRow("export format") << QStringList{"--export", "dashboard.jpg"} << 2 << QByteArray()
                                       << QByteArray(
                                              "hsmc-lab: --export: the file name must end in .png, .svg or .pdf\n");
    }
    void labAnswersWithoutDisplay()
    {
        QFETCH(QStringList, args);
        QFETCH(int, exitCode);
        QFETCH(QByteArray, out);
        QFETCH(QByteArray, err);
        const Run r = runHeadless(QStringLiteral(HSMC_LAB_PATH), args);
        QVERIFY2(r.exitCode == exitCode, r.err.constData());
        QVERIFY2(out.isEmpty() ? r.out.isEmpty() : r.out.startsWith(out), r.out.constData());
        QVERIFY2(err.isEmpty() ? r.err.isEmpty() : r.err.startsWith(err), r.err.constData());
    }

    // Qt's own options reach QApplication, which consumes them: a headless export with a style.
    void qtOptionsReachTheApplication()
    {
        QTemporaryDir dir;
        const QString png = dir.filePath(QStringLiteral("dashboard.png"));
        const Run r = runHeadless(QStringLiteral(HSMC_LAB_PATH),
                                  {"-platform", "offscreen", "-style", "Fusion", "--duration", "0.2", "--export", png});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(QFile::exists(png));
    }
#endif
};

QTEST_GUILESS_MAIN(TestLabCommandLine)
#include "tst_labcommandline.moc"
