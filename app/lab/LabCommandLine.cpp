// SPDX-License-Identifier: MIT
#include "LabCommandLine.h"

#include "plants/Plant.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QCoreApplication>

#include <cmath>
#include <string>
#include <vector>

namespace hsmc::app {

namespace {

// The options QGuiApplication and QApplication take from argv themselves (Qt 6's documentation of
// their constructors). Declared here so the parse before QApplication accepts them; hidden from
// --help, listed by --help-all.
struct QtOption {
    const char* name;
    const char* valueName;  // nullptr: a switch
    const char* description;
};
constexpr QtOption kQtOptions[] = {
    {"platform", "NAME", "The platform plugin: xcb, wayland, offscreen, …"},
    {"platformpluginpath", "PATH", "Where to look for platform plugins."},
    {"platformtheme", "NAME", "The platform theme."},
    {"plugin", "NAME", "An extra plugin to load (e.g. an input device)."},
    {"qmljsdebugger", "PORT", "Enables the QML/JS debugger on a port."},
    {"qwindowgeometry", "GEOMETRY", "The first window's geometry, X11 syntax (WxH+X+Y)."},
    {"qwindowicon", "ICON", "The default window icon."},
    {"qwindowtitle", "TITLE", "The first window's title."},
    {"reverse", nullptr, "Lays the window out right to left."},
    {"session", "SESSION", "Restores the application from an earlier session."},
    {"display", "DISPLAY", "The X server to use (X11)."},
    {"geometry", "GEOMETRY", "The first window's geometry (X11)."},
    {"style", "STYLE", "The widget style: Fusion, Windows, …"},
    {"stylesheet", "FILE", "A Qt style sheet for the whole application."},
    {"widgetcount", nullptr, "Prints how many widgets were left at exit (debugging)."},
};

const QString kUsage = QStringLiteral(
    "Usage: hsmc-lab [--preset FILE | --plant ID] [--run] [--rate R] [--presentation] [--fresh]\n"
    "       hsmc-lab [--preset FILE | --plant ID] --export FILE [--export-size WxH] [--dpi N] [--duration S]\n");

const QString kExitCodes = QStringLiteral(
    "\nExit status: 0 success; 1 the export could not be written; 2 bad input (one line on standard\n"
    "error); 3 the exported run stopped early (diverged or became singular).\n");

struct Parser {
    QCommandLineParser p;
    QCommandLineOption help = p.addHelpOption();
    QCommandLineOption version = p.addVersionOption();
    QCommandLineOption preset{QStringList{QStringLiteral("p"), QStringLiteral("preset")},
                              QStringLiteral("Start on the preset FILE (JSON, or a :/presets/… resource)."),
                              QStringLiteral("FILE")};
    QCommandLineOption plant{
        QStringLiteral("plant"),
        QString::fromStdString("Start on the paper case of a plant: one of " + hsmc::core::plantIdList() + "."),
        QStringLiteral("ID")};
    QCommandLineOption run{QStringList{QStringLiteral("r"), QStringLiteral("run")},
                           QStringLiteral("Start running at once (class demo / kiosk).")};
    QCommandLineOption rate{QStringLiteral("rate"),
                            QStringLiteral("Simulation rate: 0.1 … 10 × real time, 0 = as fast as possible."),
                            QStringLiteral("R"), QStringLiteral("1")};
    QCommandLineOption presentation{QStringLiteral("presentation"),
                                    QStringLiteral("Start in presentation mode (large fonts, thick lines).")};
    QCommandLineOption fresh{
        QStringLiteral("fresh"),
        QStringLiteral("Do not restore the last session's scenario (start on the default preset).")};
    QCommandLineOption exportTo{
        QStringLiteral("export"),
        QStringLiteral("Headless: run the scenario to its end and write the dashboard to FILE (.png, .svg or .pdf)."),
        QStringLiteral("FILE")};
    QCommandLineOption exportSize{QStringLiteral("export-size"),
                                  QStringLiteral("With --export: the size in pixels (default 1800x1200)."),
                                  QStringLiteral("WxH"), QStringLiteral("1800x1200")};
    QCommandLineOption dpi{QStringLiteral("dpi"), QStringLiteral("With --export: the resolution (default 150)."),
                           QStringLiteral("N"), QStringLiteral("150")};
    QCommandLineOption duration{QStringLiteral("duration"),
                                QStringLiteral("With --export: simulated seconds (default: the scenario's)."),
                                QStringLiteral("S")};

    explicit Parser(bool showQtOptions)
    {
        p.setApplicationDescription(
            QStringLiteral("HSMC Lab: HRSMC and HRFSMC side by side on an under-actuated plant."));
        // Qt's options are single-dash words (-platform offscreen), as QApplication reads them.
        p.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
        p.addOptions({exportTo, exportSize, dpi, duration, fresh, plant, presentation, preset, run, rate});
        for (const QtOption& q : kQtOptions) {
            QCommandLineOption o(QString::fromLatin1(q.name), QString::fromUtf8(q.description));
            if (q.valueName) o.setValueName(QString::fromLatin1(q.valueName));
            if (!showQtOptions) o.setFlags(QCommandLineOption::HiddenFromHelp);
            p.addOption(o);
        }
    }

    // Qt's own help text names the program from QCoreApplication, which does not exist yet.
    QString helpText() const
    {
        const QString text = p.helpText();
        const qsizetype firstLine = text.indexOf(QLatin1Char('\n'));
        return kUsage + (firstLine < 0 ? QString() : text.mid(firstLine + 1)) + kExitCodes;
    }
};

LabCommandLine refuse(const QString& message)
{
    LabCommandLine r;
    r.exitCode = 2;
    r.err = QStringLiteral("hsmc-lab: ") + message + QStringLiteral("\nTry 'hsmc-lab --help'.\n");
    return r;
}

LabCommandLine reply(const QString& text)
{
    LabCommandLine r;
    r.out = text;
    return r;
}

}  // namespace

LabCommandLine LabCommandLine::parse(const QStringList& arguments)
{
    Parser cli(false);
    QCommandLineParser& p = cli.p;
    if (!p.parse(arguments.isEmpty() ? QStringList{QStringLiteral("hsmc-lab")} : arguments))
        return refuse(p.errorText());
    if (p.isSet(QStringLiteral("help-all"))) return reply(Parser(true).helpText());
    if (p.isSet(cli.help)) return reply(cli.helpText());
    if (p.isSet(cli.version))
        return reply(QStringLiteral("hsmc-lab ") + QCoreApplication::applicationVersion() + QLatin1Char('\n'));
    if (!p.positionalArguments().isEmpty())
        return refuse(QStringLiteral("unexpected argument '%1'").arg(p.positionalArguments().first()));

    Options o;
    o.run = p.isSet(cli.run);
    o.presentation = p.isSet(cli.presentation);
    o.fresh = p.isSet(cli.fresh);
    if (p.isSet(cli.preset)) {
        o.presetPath = p.value(cli.preset);
        if (o.presetPath.isEmpty()) return refuse(QStringLiteral("--preset: the file name is empty"));
    }
    if (p.isSet(cli.plant)) {
        if (p.isSet(cli.preset))
            return refuse(QStringLiteral("--preset and --plant do not go together (a preset names its plant)"));
        o.plant = p.value(cli.plant);
        const std::vector<std::string> ids = core::plantIds();
        QStringList known;
        for (const std::string& id : ids) known << QString::fromStdString(id);
        if (!known.contains(o.plant))
            return refuse(QStringLiteral("--plant: '%1' is not a plant the lab knows (known: %2)")
                              .arg(o.plant, known.join(QStringLiteral(", "))));
    }
    if (p.isSet(cli.rate)) {
        bool ok = false;
        const double rate = p.value(cli.rate).toDouble(&ok);
        if (!ok || !std::isfinite(rate) || rate < 0.0 || (rate > 0.0 && (rate < 0.1 || rate > 10.0)))
            return refuse(QStringLiteral("--rate must be 0 or between 0.1 and 10"));
        o.rate = rate;
    }

    if (!p.isSet(cli.exportTo)) {
        for (const QCommandLineOption* only : {&cli.exportSize, &cli.dpi, &cli.duration})
            if (p.isSet(*only))
                return refuse(QStringLiteral("--%1 applies only with --export").arg(only->names().constFirst()));
        LabCommandLine r;
        r.options = o;
        return r;
    }
    Export e;
    e.path = p.value(cli.exportTo);
    if (e.path.isEmpty()) return refuse(QStringLiteral("--export: the file name is empty"));
    const QStringList wh = p.value(cli.exportSize).split(QLatin1Char('x'));
    bool okW = false, okH = false, okDpi = false;
    e.width = wh.size() == 2 ? wh[0].toInt(&okW) : 0;
    e.height = wh.size() == 2 ? wh[1].toInt(&okH) : 0;
    if (!okW || !okH || e.width < 200 || e.height < 150 || e.width > 20000 || e.height > 20000)
        return refuse(QStringLiteral("--export-size must be WxH in pixels, 200x150 to 20000x20000"));
    e.dpi = p.value(cli.dpi).toInt(&okDpi);
    if (!okDpi || e.dpi < 30 || e.dpi > 1200)
        return refuse(QStringLiteral("--dpi must be a whole number from 30 to 1200"));
    if (p.isSet(cli.duration)) {
        bool ok = false;
        const double d = p.value(cli.duration).toDouble(&ok);
        if (!ok || !std::isfinite(d) || !(d > 0.0) || d > 3600.0)
            return refuse(QStringLiteral("--duration must be a number of seconds in (0, 3600]"));
        e.duration = d;
    }
    o.exportTo = e;
    LabCommandLine r;
    r.options = o;
    return r;
}

}  // namespace hsmc::app
