// SPDX-License-Identifier: MIT
#include "LabActions.h"

#include "QtText.h"

#include "PlotPanel.h"

#include "widgets/LaneLabels.h"

#include "io/Preset.h"
#include "plants/Plant.h"
#include "sim/Scenario.h"

#include <QAction>
#include <QActionGroup>
#include <QCoreApplication>
#include <QFileInfo>
#include <QIcon>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSignalBlocker>
#include <QWidget>

namespace hsmc::ui {

namespace {
using io::qs;
}  // namespace

QAction* LabActions::make(const QString& name, const QString& text, const QKeySequence& key, const QString& tip)
{
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    a->setShortcut(key);
    if (!tip.isEmpty()) {
        a->setToolTip(QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
        a->setStatusTip(tip);
    }
    a->setShortcutContext(Qt::WindowShortcut);
    host_->addAction(a);
    return a;
}

LabActions::LabActions(QWidget* host) : QObject(host), host_(host)
{
    run =
        make(QStringLiteral("actionRun"), tr("&Run"), QKeySequence(Qt::Key_Space), tr("Run or pause both controllers"));
    run->setCheckable(true);
    run->setIcon(QIcon(QStringLiteral(":/icons/run.svg")));
    step = make(QStringLiteral("actionStep"), tr("&Step one sample"), QKeySequence(Qt::Key_S),
                tr("Advance exactly one control sample Ts, then pause"));
    step->setIcon(QIcon(QStringLiteral(":/icons/step.svg")));
    reset = make(QStringLiteral("actionReset"), tr("R&eset"), QKeySequence(Qt::Key_R),
                 tr("Back to t = 0 and the initial state, same parameters"));
    reset->setIcon(QIcon(QStringLiteral(":/icons/reset.svg")));
    kick = make(QStringLiteral("actionKick"), tr("&Kick the plant"), QKeySequence(Qt::Key_K),
                tr("Push both plants at the same sample: a torque on a joint or a force on the cart, as set in "
                   "the Kick button's drop-down; Ctrl+drag on an animation pushes the part you drag"));
    duration = make(QStringLiteral("actionDuration"), tr("Stop at a fixed &duration"), QKeySequence(Qt::Key_D),
                    tr("Stop by itself at the duration (otherwise run until paused)"));
    duration->setCheckable(true);
    faster = make(QStringLiteral("actionFaster"), tr("&Faster"), QKeySequence(Qt::Key_BracketRight),
                  tr("Next faster simulation rate"));
    slower = make(QStringLiteral("actionSlower"), tr("S&lower"), QKeySequence(Qt::Key_BracketLeft),
                  tr("Next slower simulation rate"));
    fastest = make(QStringLiteral("actionFastest"), tr("As fast as &possible"), QKeySequence(tr("Ctrl+F")),
                   tr("Run without real-time pacing"));
    overlay = make(QStringLiteral("actionOverlay"), tr("&Overlay both controllers"), QKeySequence(Qt::Key_O),
                   tr("One plot per row with both controllers, instead of side by side"));
    overlay->setCheckable(true);
    resetZoom = make(QStringLiteral("actionResetZoom"), tr("Reset &zoom"), QKeySequence(Qt::Key_Z),
                     tr("Back to following the run after zooming or panning"));
    presentation = make(QStringLiteral("actionPresentation"), tr("&Presentation mode"), QKeySequence(Qt::Key_F5),
                        tr("Projector layout: full screen, the animation and every text large, the docks hidden "
                           "(F6 shows them), Tab and Up / Down tune a parameter; F5 again restores the layout"));
    presentation->setCheckable(true);
    keepReference = make(QStringLiteral("actionKeepReference"), tr("&Keep as reference"), QKeySequence(Qt::Key_G),
                         tr("The run so far becomes the reference: drawn pale under the live curves of every plot, "
                            "its whole-run measures beside the live ones"));
    clearReference = make(QStringLiteral("actionClearReference"), tr("C&lear reference"), QKeySequence(tr("Shift+G")),
                          tr("Remove the reference run from the plots and the metrics"));
    autoReference =
        make(QStringLiteral("actionAutoReference"), tr("Reset and load keep the run as &reference"), QKeySequence(),
             tr("Before a reset or a preset load clears the plots, the run becomes the "
                "reference (a run of another plant is dropped)"));
    autoReference->setCheckable(true);
    autoReference->setChecked(true);

    plants = new QActionGroup(this);
    int i = 0;
    for (const std::string& id : core::plantIds()) {
        const auto plant = core::makePlant(id);
        const QString qid = QString::fromStdString(id);
        QAction* a = make(QStringLiteral("actionPlant_") + qid, qs(plant->displayName()),
                          QKeySequence(QStringLiteral("Ctrl+%1").arg(++i)), tr("Load this plant's paper case"));
        a->setCheckable(true);
        a->setData(qid);
        plants->addAction(a);
    }

    reproduce = new QAction(tr("Reproduce the paper's &figures…"), this);
    reproduce->setObjectName(QStringLiteral("actionReproduce"));
    reproduce->setStatusTip(tr("Run the paper's eight cases in the background and write figures, traces and a report"));

    robustness = new QAction(tr("R&obustness study…"), this);
    robustness->setObjectName(QStringLiteral("actionRobustness"));
    robustness->setShortcut(QKeySequence(tr("Ctrl+Shift+R")));
    robustness->setStatusTip(
        tr("Vary parameters, errors or the initial state over a grid or random draws and map "
           "where each controller succeeds, while the lab keeps running"));
    host_->addAction(robustness);

    tune = new QAction(tr("&Tune gains…"), this);
    tune->setObjectName(QStringLiteral("actionTune"));
    tune->setStatusTip(
        tr("Let an optimiser tune a controller's gains on the lab's scenario, while the lab keeps running"));
    host_->addAction(tune);

    // File actions: menu entries first, with a shortcut where there is one.
    auto file = [this](const QString& name, const QString& text, const QKeySequence& key, const QString& status) {
        auto* a = new QAction(text, this);
        a->setObjectName(name);
        a->setShortcut(key);
        if (!status.isEmpty()) a->setStatusTip(status);
        host_->addAction(a);
        return a;
    };
    open = file(QStringLiteral("actionOpen"), tr("&Open preset…"), QKeySequence::Open, {});
    openFromCsv = file(QStringLiteral("actionOpenFromCsv"), tr("Open preset from &CSV…"), QKeySequence(),
                       tr("Load the preset stored in the comments of a trace CSV exported by HSMC Lab"));
    save = file(QStringLiteral("actionSave"), tr("&Save preset"), QKeySequence::Save, {});
    saveAs = file(QStringLiteral("actionSaveAs"), tr("Save preset &as…"), QKeySequence(tr("Ctrl+Shift+S")), {});
    exportCsv = file(QStringLiteral("actionExportCsv"), tr("Export run to &CSV…"), QKeySequence(tr("Ctrl+E")),
                     tr("Both controllers' samples since the last load or reset, with the preset in the comments"));
    saveRun = file(QStringLiteral("actionSaveRunAsPreset"), tr("Save &run as preset…"), QKeySequence(),
                   tr("The run since the last load or reset as a preset: its starting values and every edit and kick "
                      "at its sample, which hsmc-cli run --preset replays exactly"));
    exportDashboard = file(QStringLiteral("actionExportDashboard"), tr("The whole &dashboard…"),
                           QKeySequence(tr("Ctrl+Shift+E")), {});
    quit = file(QStringLiteral("actionQuit"), tr("&Quit"), QKeySequence::Quit, {});
    connect(quit, &QAction::triggered, host_, &QWidget::close);
}

void LabActions::showRunning(bool running)
{
    const QSignalBlocker b(run);
    run->setChecked(running);
    run->setText(running ? tr("&Pause") : tr("&Run"));
    run->setIcon(QIcon(running ? QStringLiteral(":/icons/pause.svg") : QStringLiteral(":/icons/run.svg")));
}

void LabActions::checkPlant(const QString& plantId)
{
    for (QAction* a : plants->actions()) a->setChecked(a->data().toString() == plantId);
}

void LabActions::buildMenus(QMenuBar* bar, const PlotPanel* plots, const QList<QAction*>& viewToggles)
{
    QMenu* fileMenu = bar->addMenu(tr("&File"));
    fileMenu->addAction(open);
    QMenu* builtIn = fileMenu->addMenu(tr("&Built-in presets"));
    builtIn->setObjectName(QStringLiteral("builtInPresetsMenu"));
    for (const QString& path : io::builtInPresets()) {
        const io::PresetInfo info = io::presetInfoFromFile(path);
        const QString base = QFileInfo(path).completeBaseName();
        QAction* a = builtIn->addAction(info.name.isEmpty() ? base : info.name, this,
                                        [this, path] { emit presetRequested(path); });
        a->setObjectName(QStringLiteral("actionPreset_") + base);
        a->setStatusTip(info.description);
        a->setToolTip(info.description);
    }
    builtIn->setToolTipsVisible(true);
    fileMenu->addAction(openFromCsv);
    fileMenu->addSeparator();
    fileMenu->addAction(save);
    fileMenu->addAction(saveAs);
    fileMenu->addSeparator();
    fileMenu->addAction(exportCsv);
    fileMenu->addAction(saveRun);
    QMenu* exp = fileMenu->addMenu(tr("E&xport image"));
    exp->setObjectName(QStringLiteral("exportImageMenu"));
    exp->addAction(exportDashboard);
    exp->addSeparator();
    // One entry per visible plot, rebuilt on opening (the rows depend on the plant and the overlay).
    connect(exp, &QMenu::aboutToShow, this, [this, exp, plots] {
        for (QAction* a : exp->actions())
            if (a != exportDashboard && !a->isSeparator()) {
                exp->removeAction(a);
                a->deleteLater();
            }
        for (const DashboardCell& c : plots->dashboardCells()) {
            QwtPlot* p = c.plot;
            exp->addAction(tr("Plot: %1…").arg(plots->plotName(p)), this, [this, p] { emit exportPlotRequested(p); });
        }
    });
    fileMenu->addSeparator();
    fileMenu->addAction(quit);

    QMenu* sim = bar->addMenu(tr("&Simulation"));
    simulationMenu = sim;
    sim->addAction(run);
    sim->addAction(step);
    sim->addAction(reset);
    sim->addAction(kick);
    sim->addSeparator();
    sim->addAction(duration);
    sim->addSeparator();
    sim->addAction(slower);
    sim->addAction(faster);
    sim->addAction(fastest);
    sim->addSeparator();
    QMenu* plantMenu = sim->addMenu(tr("&Plant"));
    plantMenu->addActions(plants->actions());
    sim->addSeparator();
    sim->addAction(reproduce);

    QMenu* view = bar->addMenu(tr("&View"));
    view->addAction(overlay);
    view->addAction(resetZoom);
    view->addSeparator();
    view->addAction(keepReference);
    view->addAction(clearReference);
    view->addAction(autoReference);
    view->addSeparator();
    view->addAction(presentation);
    view->addSeparator();
    view->addActions(viewToggles);

    QMenu* tools = bar->addMenu(tr("&Tools"));
    tools->addAction(robustness);
    tools->addAction(tune);

    QMenu* help = bar->addMenu(tr("&Help"));
    const core::Scenario lanes;  // the default pair names the method
    struct Page {
        QString page, text;
        QKeySequence key;
    };
    const Page pages[] = {
        {QStringLiteral("method"),
         tr("The &method (%1 and %2)").arg(laneName(laneKind(lanes, 0)), laneName(laneKind(lanes, 1))),
         QKeySequence::HelpContents},
        {QStringLiteral("parameters"), tr("The &parameters"), QKeySequence(tr("Shift+F1"))},
        {QStringLiteral("class-demo"), tr("A &class demo, step by step"), QKeySequence(tr("Ctrl+F1"))},
        {QStringLiteral("figures"), tr("Reproducing the paper's &figures"), QKeySequence(tr("Alt+F1"))},
        {QStringLiteral("plants"), tr("The p&lants"), QKeySequence()},
        {QStringLiteral("real-plant"), tr("The &real plant: errors, friction, limits, noise, delay"), QKeySequence()},
        {QStringLiteral("robustness"), tr("R&obustness studies: maps, success and the statistics"), QKeySequence()},
        {QStringLiteral("tuning"), tr("&Tuning the gains: algorithms, costs and the Pareto front"), QKeySequence()},
        {QStringLiteral("conventions"), tr("&Conventions: signs, angles and units"), QKeySequence()},
        {QStringLiteral("design"), tr("How the lab is &built"), QKeySequence()}};
    for (const Page& p : pages) {
        QAction* a = help->addAction(p.text, this, [this, page = p.page] { emit helpRequested(page); });
        a->setObjectName(QStringLiteral("actionHelp_") + p.page);
        a->setShortcut(p.key);
        host_->addAction(a);
    }
    help->addSeparator();
    help->addAction(tr("&About HSMC Lab"), this, [this] {
        // The version is the CMake project's, set by main() as the application version.
        QMessageBox::about(host_, tr("About HSMC Lab"),
                           tr("<b>HSMC Lab %1</b><br>Hierarchical robust (fuzzy) sliding mode control of "
                              "under-actuated plants, after Vu, Huang &amp; Tran, TELKOMNIKA 17(6), 2019."
                              "<p>MIT licence. Built with Qt %2; based in part on the work of the Qwt project.</p>")
                               .arg(QCoreApplication::applicationVersion(), QString::fromLatin1(qVersion())));
    });
}

}  // namespace hsmc::ui
