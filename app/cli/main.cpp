// hsmc-cli: HSMC Lab's headless tool. All the work is in CliCommands.
#include "CliCommands.h"

#include <QCoreApplication>

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName("hsmc-cli");
    QCoreApplication::setOrganizationName("HSMC Lab");
    QCoreApplication::setApplicationVersion(HSMC_VERSION);
    return hsmc::app::runCli(QCoreApplication::arguments().mid(1));
}
