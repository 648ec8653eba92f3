// hsmc-lab: the interactive laboratory. A thin main: parse the command line, build the window.
//   hsmc-lab [--preset FILE | --plant ID] [--run] [--rate R] [--presentation] [--fresh]
// The last session (scenario, window layout, plot options) is restored unless --preset, --plant
// or --fresh says otherwise; --rate and --presentation win over the restored options.
#include "LabWindow.h"

#ifdef HSMC_HAVE_PRESETS
#include "io/Preset.h"
#endif

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QTextStream>

#include <exception>

int main(int argc, char** argv)
{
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
    cli.addOption(freshOpt);
    cli.addOption(plantOpt);
    cli.addOption(presentationOpt);
    cli.addOption(presetOpt);
    cli.addOption(runOpt);
    cli.addOption(rateOpt);
    cli.process(app);

    hsmc::core::Scenario scenario = hsmc::core::Scenario::paper("pendubot");
#ifdef HSMC_HAVE_PRESETS
    const QString presetPath = cli.isSet(presetOpt) ? cli.value(presetOpt) : hsmc::io::defaultPresetPath();
    const hsmc::io::PresetResult preset = hsmc::io::loadPreset(presetPath);
    if (preset.ok()) {
        scenario = *preset.scenario;
    } else if (cli.isSet(presetOpt)) {
        QTextStream(stderr) << "hsmc-lab: " << presetPath << ": " << preset.error << "\n";
        return 2;
    }
#else
    if (cli.isSet(presetOpt)) {
        QTextStream(stderr) << "hsmc-lab: --preset needs a build with presets (hsmc_io)\n";
        return 2;
    }
#endif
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
