// SPDX-License-Identifier: MIT
// hsmc-lab: the interactive laboratory. A thin main: read the command line (LabCommandLine, before
// the GUI application exists), load the scenario, build the window.
//   hsmc-lab [--preset FILE | --plant ID] [--run] [--rate R] [--presentation] [--fresh]
//   hsmc-lab [--preset FILE | --plant ID] --export FILE [--export-size WxH] [--dpi N] [--duration S]
//     headless: run the scenario for its duration as fast as possible, write the dashboard
//     (PNG, SVG or PDF by the suffix), exit 0 (1 if the file could not be written, 3 if the run
//     stopped early). No window is shown and the saved session is neither read nor written.
// The last session (scenario, window layout, plot options) is restored unless --preset, --plant
// or --fresh says otherwise; --rate and --presentation win over the restored options.
#include "LabCommandLine.h"
#include "LabDocument.h"
#include "LabWindow.h"
#include "PlotExport.h"
#include "PlotPanel.h"
#include "bridge/SimulationBridge.h"
#include "io/Preset.h"
#include "io/RunBudget.h"

#include <QAction>
#include <QApplication>
#include <QIcon>
#include <QTextStream>
#include <QTimer>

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

}  // namespace

int main(int argc, char** argv)
{
    QCoreApplication::setOrganizationName(QStringLiteral("hsmc-lab"));
    QCoreApplication::setApplicationName(QStringLiteral("hsmc-lab"));
    QCoreApplication::setApplicationVersion(QStringLiteral(HSMC_LAB_VERSION));

    // Everything that can refuse or answer does so before the GUI application exists: --help,
    // --version and bad input need no display.
    QStringList arguments;
    for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);
    const hsmc::app::LabCommandLine cli = hsmc::app::LabCommandLine::parse(arguments);
    if (!cli.options) {
        QTextStream(stdout) << cli.out;
        QTextStream(stderr) << cli.err;
        return cli.exitCode;
    }
    const hsmc::app::LabCommandLine::Options& o = *cli.options;
    if (o.exportTo && hsmc::ui::imageFormat(o.exportTo->path).isEmpty()) {
        QTextStream(stderr) << "hsmc-lab: --export: the file name must end in .png, .svg or .pdf\n";
        return 2;
    }
    hsmc::core::Scenario scenario = hsmc::core::Scenario::paper("pendubot");
    const QString presetPath = o.presetPath.isEmpty() ? hsmc::io::defaultPresetPath() : o.presetPath;
    const hsmc::io::PresetResult preset = hsmc::io::loadPreset(presetPath);
    if (preset.ok()) {
        scenario = *preset.scenario;
    } else if (!o.presetPath.isEmpty()) {
        QTextStream(stderr) << "hsmc-lab: " << presetPath << ": " << preset.error << "\n";
        return 2;
    }
    if (!o.plant.isEmpty()) scenario = hsmc::core::Scenario::paper(o.plant.toStdString());  // a known id
    if (o.exportTo && o.exportTo->duration) scenario.duration = *o.exportTo->duration;
    if (o.exportTo) {
        // A headless export runs the whole scenario before it draws: refuse one past the budget
        // (a preset with Ts = 1e-9 s would otherwise run for hours and fill memory).
        if (auto why = hsmc::io::RunBudget::dashboardExport().check(scenario)) {
            QTextStream(stderr) << "hsmc-lab: --export: " << *why << "\n";
            return 2;
        }
    }

    // Exporting is headless by definition: no window on the user's screen, no display needed.
    if (o.exportTo && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setApplicationDisplayName(QStringLiteral("HSMC Lab"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/hsmc-lab.svg")));

    if (o.exportTo) {
        hsmc::ui::ImageExportOptions options;
        options.unit = hsmc::ui::ImageExportOptions::Unit::Pixels;
        options.size = QSizeF(o.exportTo->width, o.exportTo->height);
        options.dpi = o.exportTo->dpi;
        hsmc::ui::LabWindow window(scenario);
        // The dashboard's title names the preset (its own name, else the file's), not the plant's paper case.
        if (preset.ok() && o.plant.isEmpty()) {
            const hsmc::io::PresetInfo info = hsmc::io::presetInfoFromFile(presetPath);
            window.document()->setSource(presetPath.startsWith(QLatin1Char(':')) ? QString() : presetPath, info.name,
                                         info.description);
            window.plots()->chooseRows(preset.plots);  // the preset's plot rows (none: the defaults)
        }
        if (o.presentation) window.action(QStringLiteral("actionPresentation"))->setChecked(true);
        window.resize(1600, 1000);
        window.show();  // offscreen: lays the plots out as a user would see them
        return exportDashboard(window, o.exportTo->path, options);
    }

    hsmc::ui::LabWindow window(scenario);
    // The command line wins over the restored session.
    const bool explicitScenario = !o.presetPath.isEmpty() || !o.plant.isEmpty() || o.fresh;
    // A run or a preset from the command line (a kiosk, a class): an autosave is offered in a bar,
    // not by a question that would hold the run up.
    window.startSession(!explicitScenario, o.run || !o.presetPath.isEmpty());
    if (!o.presetPath.isEmpty()) window.openPresetFile(presetPath);  // its name in the title, Save writes to it
    if (o.rate) window.setRate(*o.rate);
    if (o.presentation) window.action(QStringLiteral("actionPresentation"))->setChecked(true);
    window.show();
    if (o.run) window.run();
    return QApplication::exec();
}
