// SPDX-License-Identifier: MIT
// hsmc-cli: HSMC Lab's headless tool. All the work is in CliCommands.
#include "CliCommands.h"
#include "CompareCommand.h"
#include "Reproduce.h"
#include "StudyCommand.h"
#include "TuneCommand.h"

#include <QCoreApplication>
#include <QStringList>

#ifdef HSMC_CLI_HAVE_REPORT
#include <QApplication>
#endif

#include <cstdlib>
#include <memory>

int main(int argc, char* argv[])
{
    std::unique_ptr<QCoreApplication> app;
#ifdef HSMC_CLI_HAVE_REPORT
    // reproduce, compare, study and tune render Qwt widgets, which need a QApplication; with no display, offscreen.
    QStringList raw;
    for (int i = 1; i < argc; ++i) raw << QString::fromLocal8Bit(argv[i]);
    if (hsmc::app::wantsReproduce(raw) || hsmc::app::wantsCompare(raw) || hsmc::app::wantsStudy(raw) ||
        hsmc::app::wantsTune(raw)) {
        if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
            qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        app = std::make_unique<QApplication>(argc, argv);
    }
#endif
    if (!app) app = std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication::setApplicationName("hsmc-cli");
    QCoreApplication::setOrganizationName("HSMC Lab");
    QCoreApplication::setApplicationVersion(HSMC_VERSION);
    return hsmc::app::runCli(QCoreApplication::arguments().mid(1));
}
