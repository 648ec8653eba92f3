// hsmc-lab: the interactive laboratory. A thin main: parse the command line, build the window.
//   hsmc-lab [--preset FILE | --plant ID] [--run] [--rate R] [--presentation] [--fresh]
//   hsmc-lab [--preset FILE | --plant ID] --export FILE [--export-size WxH] [--dpi N] [--duration S]
//     headless: run the scenario for its duration as fast as possible, write the dashboard
//     (PNG, SVG or PDF by the suffix), exit 0 (1 if the file could not be written, 3 if the run
//     stopped early). No window is shown and the saved session is neither read nor written.
// The last session (scenario, window layout, plot options) is restored unless --preset, --plant
// or --fresh says otherwise; --rate and --presentation win over the restored options.
#include "LabWindow.h"

#include "io/Preset.h"

#include "PlotExport.h"
#include "PlotPanel.h"
#include "bridge/SimulationBridge.h"

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QTextStream>
#include <QTimer>

#include <exception>

namespace {

// Headless dashboard export: run to the end, give the frame timer two frames to drain the last
// samples into the plots, render, quit.
int exportDashboard(hsmc::ui::LabWindow& window, const QString& path, const hsmc::ui::ImageExportOptions& options)
{
    int code = 0;
    // Headless: a failure is a line on stderr, never a dialog nobody can click.
    window.prompts().warn = [](const QString&, const QString& text) {
        QTextStream(stderr) << "hsmc-lab: " << QString(text).replace(QLatin1Char('\n'), QLatin1Char(' ')) << "\n";
    };
    window.action(QStringLiteral("actionDuration"))->setChecked(true);
    window.plots()->setWindow(0.0);  // the whole run, not the last seconds
    window.setRate(0.0);
    QObject::connect(window.bridge(), &hsmc::ui::SimulationBridge::stopped, &window, [&](const QString& message) {
        const double end = window.bridge()->scenario().duration;
        const bool early = window.bridge()->status().simTime + 1e-9 < end;
        if (early) QTextStream(stderr) << "hsmc-lab: the run stopped early: " << message << "\n";
        QTimer::singleShot(100, &window, [&, early] {
            if (!window.exportDashboardImage(path, options)) {
                QTextStream(stderr) << "hsmc-lab: " << path << ": could not export the dashboard\n";
                code = 1;
            } else {
                code = early ? 3 : 0;
            }
            QApplication::exit(code);
        });
    });
    window.run();
    QApplication::exec();
    return code;
}

bool wantsHeadlessExport(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i)
        if (qstrcmp(argv[i], "--export") == 0 || qstrncmp(argv[i], "--export=", 9) == 0) return true;
    return false;
}

}  // namespace

int main(int argc, char** argv)
{
    // Exporting is headless by definition: no window on the user's screen, no display needed.
    if (wantsHeadlessExport(argc, argv) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("hsmc-lab"));
    QApplication::setApplicationName(QStringLiteral("hsmc-lab"));
    QApplication::setApplicationDisplayName(QStringLiteral("HSMC Lab"));
    QApplication::setApplicationVersion(QStringLiteral(HSMC_LAB_VERSION));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/hsmc-lab.svg")));

    QCommandLineParser cli;
    cli.setApplicationDescription(
        QStringLiteral("HSMC Lab: HRSMC and HRFSMC side by side on an under-actuated plant."));
    cli.addHelpOption();
    cli.addVersionOption();
    const QCommandLineOption presetOpt(QStringList{QStringLiteral("p"), QStringLiteral("preset")},
                                       QStringLiteral("Start on the preset FILE (JSON, or a :/presets/… resource)."),
                                       QStringLiteral("FILE"));
    const QCommandLineOption runOpt(QStringList{QStringLiteral("r"), QStringLiteral("run")},
                                    QStringLiteral("Start running at once (class demo / kiosk)."));
    const QCommandLineOption rateOpt(QStringLiteral("rate"),
                                     QStringLiteral("Simulation rate: 0.1 … 10 × real time, 0 = as fast as possible."),
                                     QStringLiteral("R"), QStringLiteral("1"));
    const QCommandLineOption plantOpt(
        QStringLiteral("plant"),
        QStringLiteral("Start on the paper case of a plant: pendubot or cart-double-pendulum."), QStringLiteral("ID"));
    const QCommandLineOption presentationOpt(QStringLiteral("presentation"),
                                             QStringLiteral("Start in presentation mode (large fonts, thick lines)."));
    const QCommandLineOption freshOpt(
        QStringLiteral("fresh"),
        QStringLiteral("Do not restore the last session's scenario (start on the default preset)."));
    const QCommandLineOption exportOpt(
        QStringLiteral("export"),
        QStringLiteral("Headless: run the scenario to its end and write the dashboard to FILE (.png, .svg or .pdf)."),
        QStringLiteral("FILE"));
    const QCommandLineOption exportSizeOpt(
        QStringLiteral("export-size"), QStringLiteral("Size of the exported dashboard in pixels (default 1800x1200)."),
        QStringLiteral("WxH"), QStringLiteral("1800x1200"));
    const QCommandLineOption dpiOpt(QStringLiteral("dpi"), QStringLiteral("Resolution of the export (default 150)."),
                                    QStringLiteral("N"), QStringLiteral("150"));
    const QCommandLineOption durationOpt(QStringLiteral("duration"),
                                         QStringLiteral("With --export: simulated seconds (default: the scenario's)."),
                                         QStringLiteral("S"));
    cli.addOption(exportOpt);
    cli.addOption(exportSizeOpt);
    cli.addOption(dpiOpt);
    cli.addOption(durationOpt);
    cli.addOption(freshOpt);
    cli.addOption(plantOpt);
    cli.addOption(presentationOpt);
    cli.addOption(presetOpt);
    cli.addOption(runOpt);
    cli.addOption(rateOpt);
    cli.process(app);

    hsmc::core::Scenario scenario = hsmc::core::Scenario::paper("pendubot");
    const QString presetPath = cli.isSet(presetOpt) ? cli.value(presetOpt) : hsmc::io::defaultPresetPath();
    const hsmc::io::PresetResult preset = hsmc::io::loadPreset(presetPath);
    if (preset.ok()) {
        scenario = *preset.scenario;
    } else if (cli.isSet(presetOpt)) {
        QTextStream(stderr) << "hsmc-lab: " << presetPath << ": " << preset.error << "\n";
        return 2;
    }
    bool rateOk = false;
    const double rate = cli.value(rateOpt).toDouble(&rateOk);
    if (!rateOk || rate < 0.0 || (rate > 0.0 && (rate < 0.1 || rate > 10.0))) {
        QTextStream(stderr) << "hsmc-lab: --rate must be 0 or between 0.1 and 10\n";
        return 2;
    }

    if (cli.isSet(plantOpt)) {
        try {
            scenario = hsmc::core::Scenario::paper(cli.value(plantOpt).toStdString());
        } catch (const std::exception& e) {
            QTextStream(stderr) << "hsmc-lab: --plant: " << e.what() << "\n";
            return 2;
        }
    }

    if (cli.isSet(exportOpt)) {
        hsmc::ui::ImageExportOptions options;
        options.unit = hsmc::ui::ImageExportOptions::Unit::Pixels;
        const QStringList wh = cli.value(exportSizeOpt).split(QLatin1Char('x'));
        bool okW = false, okH = false, okDpi = false;
        const int w = wh.size() == 2 ? wh[0].toInt(&okW) : 0;
        const int h = wh.size() == 2 ? wh[1].toInt(&okH) : 0;
        options.dpi = cli.value(dpiOpt).toInt(&okDpi);
        if (!okW || !okH || w < 200 || h < 150 || w > 20000 || h > 20000) {
            QTextStream(stderr) << "hsmc-lab: --export-size must be WxH in pixels, 200x150 to 20000x20000\n";
            return 2;
        }
        if (!okDpi || options.dpi < 30 || options.dpi > 1200) {
            QTextStream(stderr) << "hsmc-lab: --dpi must be a whole number from 30 to 1200\n";
            return 2;
        }
        options.size = QSizeF(w, h);
        if (hsmc::ui::imageFormat(cli.value(exportOpt)).isEmpty()) {
            QTextStream(stderr) << "hsmc-lab: --export: the file name must end in .png, .svg or .pdf\n";
            return 2;
        }
        if (cli.isSet(durationOpt)) {
            bool ok = false;
            const double d = cli.value(durationOpt).toDouble(&ok);
            if (!ok || !(d > 0.0) || d > 3600.0) {
                QTextStream(stderr) << "hsmc-lab: --duration must be a number of seconds in (0, 3600]\n";
                return 2;
            }
            scenario.duration = d;
        }
        hsmc::ui::LabWindow window(scenario);
        if (cli.isSet(presentationOpt)) window.action(QStringLiteral("actionPresentation"))->setChecked(true);
        window.resize(1600, 1000);
        window.show();  // offscreen: lays the plots out as a user would see them
        return exportDashboard(window, cli.value(exportOpt), options);
    }

    hsmc::ui::LabWindow window(scenario);
    // The command line wins over the restored session.
    const bool explicitScenario = cli.isSet(presetOpt) || cli.isSet(plantOpt) || cli.isSet(freshOpt);
    window.startSession(!explicitScenario);
    if (cli.isSet(presetOpt)) window.openPresetFile(presetPath);  // its name in the title, Save writes to it
    if (cli.isSet(rateOpt)) window.setRate(rate);
    if (cli.isSet(presentationOpt)) window.action(QStringLiteral("actionPresentation"))->setChecked(true);
    window.show();
    if (cli.isSet(runOpt)) window.run();
    return QApplication::exec();
}
