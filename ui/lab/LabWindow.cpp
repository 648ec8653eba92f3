// SPDX-License-Identifier: MIT
#include "LabWindow.h"
#include "LanePicker.h"

#include "AppliedParamsFilter.h"
#include "DataCursor.h"
#include "EditHistory.h"
#include "EditRouter.h"
#include "KeyboardHandBack.h"
#include "KickControl.h"
#include "LabActions.h"
#include "LabDocument.h"
#include "LabExporter.h"
#include "LabStatusBar.h"
#include "LabToolBar.h"
#include "LabTuning.h"
#include "MetricsTable.h"
#include "PaperReproduction.h"
#include "ParameterPanel.h"
#include "PlotContextMenu.h"
#include "PlotPanel.h"
#include "PresentationMode.h"
#include "RealPlant.h"
#include "ReferenceRun.h"
#include "ReplayBar.h"
#include "RestoreOfferBar.h"

#include "control/HierarchicalSurfaces.h"
#include "widgets/FuzzyEditor.h"
#include "widgets/HelpBrowser.h"
#include "widgets/LaneLabels.h"
#include "widgets/Palette.h"
#include "widgets/PlantView.h"
#include "widgets/ToolTips.h"

#include "io/Preset.h"
#include "io/SessionSettings.h"
#include "io/TraceExport.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QMenu>
#include <QMenuBar>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QTimer>
#include <QToolButton>

#include <algorithm>
#include <exception>
#include <utility>

namespace hsmc::ui {

namespace {
constexpr int kFrameMs = 25;          // 40 frames per second
constexpr int kMetricsEveryMs = 250;  // the table and the status bar, four times a second
}  // namespace

LabWindow::LabWindow(const core::Scenario& initial, QWidget* parent) : QMainWindow(parent)
{
    setObjectName(QStringLiteral("labWindow"));
    setWindowTitle(tr("HSMC Lab — hierarchical sliding mode control"));
    prompts_ = LabPrompts::defaults(this);
    ToolTips::install();  // long tooltips wrap instead of running off the screen
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

    bridge_ = new SimulationBridge(this);
    plots_ = new PlotPanel(this);
    setCentralWidget(plots_);
    document_ = new LabDocument(this);
    restoreOffer_ = new RestoreOfferBar(plots_);
    connect(document_, &LabDocument::autosaveOffered, restoreOffer_, &RestoreOfferBar::offer);
    connect(restoreOffer_, &RestoreOfferBar::restoreRequested, this, [this] {
        document_->restoreAutosave(prompts_);
        if (document_->hasAutosaveOffer()) restoreOffer_->show();  // "Cancel" at the save question: still offered
    });
    connect(restoreOffer_, &RestoreOfferBar::discardRequested, document_, &LabDocument::discardAutosave);
    actions_ = new LabActions(this);
    buildDocks();
    toolBar_ = new LabToolBar(*actions_, action(QStringLiteral("actionFuzzyEditor")), this);
    addToolBar(toolBar_);
    realPlant_ = new RealPlant(this, bridge_, findChild<QDockWidget*>(QStringLiteral("parametersDock")));
    toolBar_->addDemoAction(realPlant_->realisticAction());
    kick_ = new KickControl(actions_->kick, this);
    toolBar_->addExtra(kick_->button());
    QList<QAction*> dockToggles;
    for (QDockWidget* d : findChildren<QDockWidget*>()) dockToggles << d->toggleViewAction();
    actions_->buildMenus(menuBar(), plots_, dockToggles);
    actions_->simulationMenu->insertAction(actions_->reproduce, realPlant_->realisticAction());
    actions_->simulationMenu->insertSeparator(actions_->reproduce);
    status_ = new LabStatusBar(this);
    setStatusBar(status_);
    edits_ = new EditRouter(bridge_, this);
    tuning_ = new LabTuning({bridge_, edits_, params_, fuzzy_, plots_, this}, [this] { run(); });
    realPlant_->wire(edits_, tuning_->history(), params_, plots_);
    exporter_ = new LabExporter(prompts_, recorder_, *plots_, *document_, this);
    plotMenus_ = new PlotContextMenu(plots_, actions_->resetZoom, this);
    cursor_ = new DataCursor(plots_, this);
    replay_ = new ReplayBar({bridge_, &recorder_, plots_, cursor_, {views_[0], views_[1]}}, this);
    addToolBar(Qt::BottomToolBarArea, replay_);
    connect(replay_, &ReplayBar::continued, this, [this] { accepted(); });
    connect(replay_, &ReplayBar::message, status_, &QStatusBar::showMessage);
    presentation_ = new PresentationMode(this, toolBar_, plots_, params_, actions_->presentation);
    reference_ = new ReferenceRun(plots_, metrics_, this);
    reference_->wire(*actions_);
    connect(reference_, &ReferenceRun::changed, this,
            [this](bool, const QString& m) { status_->showMessage(m, 6000); });
    wireActions();
    wireFiles();

    connect(bridge_, &SimulationBridge::cleared, this, [this] {
        reference_->runEnding();  // the run about to go becomes the reference (before the plots clear)
        plots_->clear();
        plots_->setEditBaseline(bridge_->scenario());
        metrics_->clear();
        metrics_->setScenario(bridge_->scenario());
        haveLatest_ = false;
        recorder_.start(bridge_->scenario());  // load or reset: a new recording
        showInitialState();
    });
    // An applied edit: a mark on the plots of the lanes it changed, and those lanes' live metrics
    // start again from it.
    connect(bridge_, &SimulationBridge::eventApplied, plots_, &PlotPanel::addEdit);
    connect(bridge_, &SimulationBridge::eventApplied, metrics_, &MetricsTable::edited);
    connect(bridge_, &SimulationBridge::editApplied, this,
            [this](double t, const QString& what) { recorder_.addEdit(t, what); });
    connect(bridge_, &SimulationBridge::eventApplied, this,
            [this](double, const core::Event& e) { recorder_.addEvent(e); });
    applied_ = new AppliedParamsFilter(bridge_, this);
    connect(bridge_, &SimulationBridge::paramsApplied, applied_, &AppliedParamsFilter::report);
    connect(applied_, &AppliedParamsFilter::show, this, &LabWindow::onParamsApplied);
    connect(bridge_, &SimulationBridge::statusChanged, this,
            [this](const BridgeStatus& s) { actions_->showRunning(s.running); });
    connect(bridge_, &SimulationBridge::stopped, this, [this](const QString& message) {
        actions_->showRunning(false);
        status_->showMessage(message, 10000);
    });

    frame_ = new QTimer(this);
    frame_->setTimerType(Qt::PreciseTimer);
    connect(frame_, &QTimer::timeout, this, &LabWindow::onFrame);
    frame_->start(kFrameMs);
    metricsClock_.start();

    QString error;
    if (!loadScenario(initial, &error)) {
        status_->showMessage(tr("Could not load the scenario: %1 — the paper's Pendubot is shown instead.").arg(error),
                             15000);
        loadScenario(core::Scenario::paper("pendubot"));
    }

    KeyboardHandBack::install();  // Enter/Escape in the seed, the duration, …: the shortcuts work again

    if (const QScreen* screen = QApplication::primaryScreen()) {
        const QRect avail = screen->availableGeometry();
        resize(std::min(avail.width(), 1800) * 95 / 100, std::min(avail.height(), 1060) * 95 / 100);
    }
}

LabWindow::~LabWindow()
{
    frame_->stop();
}

QAction* LabWindow::action(const QString& name) const
{
    return findChild<QAction*>(name);
}

void LabWindow::wireActions()
{
    connect(actions_->run, &QAction::triggered, this, [this](bool on) { on ? run() : pause(); });
    // A kick (the action or Ctrl+drag on an animation) goes to both lanes at one sample.
    for (PlantView* view : views_) kick_->watch(view);
    connect(kick_, &KickControl::kickRequested, this, [this](int joint, double size, double duration) {
        QString why;
        if (!bridge_->kick(joint, size, duration, &why)) status_->showMessage(tr("Kick refused: %1").arg(why), 10000);
    });
    connect(actions_->step, &QAction::triggered, this, [this] {
        actions_->showRunning(false);
        bridge_->stepOnce();
    });
    connect(actions_->reset, &QAction::triggered, bridge_, &SimulationBridge::reset);
    connect(actions_->duration, &QAction::toggled, this, [this] { applyDuration(); });
    connect(actions_->overlay, &QAction::toggled, plots_, &PlotPanel::setOverlay);
    connect(actions_->resetZoom, &QAction::triggered, plots_, &PlotPanel::resetZoom);
    connect(status_, &LabStatusBar::followRequested, plots_, &PlotPanel::resetZoom);
    connect(actions_->presentation, &QAction::toggled, presentation_, &PresentationMode::setActive);
    for (QAction* a : actions_->plants->actions())
        connect(a, &QAction::triggered, this, [this, id = a->data().toString()] { switchPlant(id); });
    connect(actions_->reproduce, &QAction::triggered, this,
            [this] { startPaperReproduction(this, prompts_, status_); });
    connect(actions_->robustness, &QAction::triggered, this, [this] { showRobustness(); });
    connect(actions_->tune, &QAction::triggered, this, [this] { showTune(); });
    connect(actions_, &LabActions::helpRequested, this, &LabWindow::showHelp);
    connect(actions_, &LabActions::exportPlotRequested, exporter_, &LabExporter::exportPlotDialog);

    connect(toolBar_, &LabToolBar::plantChosen, this, &LabWindow::switchPlant);
    connect(toolBar_, &LabToolBar::rateChanged, bridge_, &SimulationBridge::setRate);
    connect(toolBar_, &LabToolBar::durationChanged, this, [this] { applyDuration(); });
    connect(toolBar_, &LabToolBar::windowChanged, plots_, &PlotPanel::setWindow);

    // Edits: panels → router → bridge; what the simulation applied comes back in onParamsApplied.
    connect(params_, &ParameterPanel::parameterEdited, edits_, &EditRouter::editParameter);
    connect(params_, &ParameterPanel::mismatchEdited, edits_, &EditRouter::editMismatch);
    connect(params_, &ParameterPanel::simulationEdited, edits_, &EditRouter::editSimulation);
    connect(params_->lanePicker(), &LanePicker::picked, this, [this](int lane, const QString& controller) {
        QString error;
        if (!setLaneController(lane, controller, &error)) {
            refuse(error);
            params_->lanePicker()->setScenario(bridge_->scenario());
        }
    });
    connect(fuzzy_, &FuzzyEditor::paramsEdited, edits_, &EditRouter::editFuzzy);
    // A report that came during a drag was not shown: once the last one is in, show what is held.
    connect(fuzzy_, &FuzzyEditor::dragFinished, this, [this] {
        QTimer::singleShot(100, this, [this] {
            onParamsApplied(EditRouter::kFuzzyLane, bridge_->appliedParams(EditRouter::kFuzzyLane));
        });
    });
    connect(edits_, &EditRouter::accepted, this, &LabWindow::accepted);
    connect(edits_, &EditRouter::refused, this, &LabWindow::refuse);
    connect(edits_, &EditRouter::samplePeriodChanged, plots_, &PlotPanel::setSamplePeriod);
    connect(edits_, &EditRouter::samplePeriodChanged, this, [this](double ts) {
        for (PlantView* v : views_) v->setSamplePeriod(ts);
    });
}

void LabWindow::showInitialState()
{
    // After a load or a reset nothing has run yet: the animation, the fuzzy editor's S_n marker
    // and the time show the initial state, not the last frame of the run before.
    const core::Scenario& sc = bridge_->scenario();
    for (PlantView* v : views_) v->setState(sc.x0, 0.0, 0.0);
    if (sc.lanes.size() > EditRouter::kFuzzyLane)
        fuzzy_->setLiveSurface(core::HierarchicalSurfaces::evaluate(sc.lanes[EditRouter::kFuzzyLane].params, sc.x0).Sn);
    status_->showTime(0.0);
}

void LabWindow::buildDocks()
{
    // Left: the parameters, with the fuzzy editor as a tab beside them.
    params_ = new ParameterPanel;
    auto* scroll = new QScrollArea;
    scroll->setWidget(params_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* paramDock = new QDockWidget(tr("Parameters"), this);
    paramDock->setObjectName(QStringLiteral("parametersDock"));
    paramDock->setWidget(scroll);
    paramDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                           QDockWidget::DockWidgetClosable);
    addDockWidget(Qt::LeftDockWidgetArea, paramDock);

    // The fuzzy editor wants the full width (memberships beside the switching curve): a bottom
    // dock, shown with F (View menu, toolbar); in a scroll area so it never forces the window wider.
    fuzzy_ = new FuzzyEditor;
    fuzzy_->setObjectName(QStringLiteral("fuzzyEditor"));
    auto* fuzzyScroll = new QScrollArea;
    fuzzyScroll->setWidget(fuzzy_);
    fuzzyScroll->setWidgetResizable(true);
    fuzzyScroll->setFrameShape(QFrame::NoFrame);
    fuzzyScroll->setMinimumSize(260, 220);
    const core::Scenario lanes;  // the fuzzy block belongs to the default pair's second lane
    auto* fuzzyDock = new QDockWidget(
        tr("Fuzzy gain η(Sₙ) of %1 — drag a ◆ to move a set").arg(laneName(laneKind(lanes, EditRouter::kFuzzyLane))),
        this);
    fuzzyDock->setObjectName(QStringLiteral("fuzzyDock"));
    fuzzyDock->setWidget(fuzzyScroll);
    addDockWidget(Qt::BottomDockWidgetArea, fuzzyDock);
    fuzzyDock->hide();
    QAction* fuzzyAct = fuzzyDock->toggleViewAction();
    fuzzyAct->setObjectName(QStringLiteral("actionFuzzyEditor"));
    fuzzyAct->setText(tr("&Fuzzy editor"));
    fuzzyAct->setShortcut(QKeySequence(Qt::Key_F));
    fuzzyAct->setToolTip(tr("Show the fuzzy block: memberships, output centres and the switching curve (F)"));
    addAction(fuzzyAct);

    // Right: the two animations side by side, the metrics below.
    auto* anim = new QWidget;
    auto* h = new QHBoxLayout(anim);
    h->setContentsMargins(2, 2, 2, 2);
    h->setSpacing(4);
    for (int lane = 0; lane < 2; ++lane) {
        views_[lane] = new PlantView(anim);
        views_[lane]->setObjectName(lane == 0 ? QStringLiteral("viewHrsmc") : QStringLiteral("viewHrfsmc"));
        views_[lane]->setMinimumSize(170, 170);
        h->addWidget(views_[lane]);
    }
    auto* animDock = new QDockWidget(tr("Animation"), this);
    animDock->setObjectName(QStringLiteral("animationDock"));
    animDock->setWidget(anim);
    addDockWidget(Qt::RightDockWidgetArea, animDock);

    metrics_ = new MetricsTable;
    auto* metricsDock = new QDockWidget(tr("Live metrics"), this);
    metricsDock->setObjectName(QStringLiteral("metricsDock"));
    metricsDock->setWidget(metrics_);
    addDockWidget(Qt::RightDockWidgetArea, metricsDock);
    scroll->setMinimumWidth(260);
    // Dock sizes only stick once the window has its geometry: apply them after the first show.
    QTimer::singleShot(0, this, [this, paramDock, animDock, metricsDock, fuzzyDock] {
        const int w = width();
        resizeDocks({paramDock, animDock}, {std::clamp(w * 2 / 9, 300, 400), std::clamp(w / 4, 300, 520)},
                    Qt::Horizontal);
        resizeDocks({animDock, metricsDock}, {height() * 50 / 100, height() * 35 / 100}, Qt::Vertical);
        resizeDocks({fuzzyDock}, {height() * 36 / 100}, Qt::Vertical);
    });
}

bool LabWindow::loadScenario(const core::Scenario& s, QString* error)
{
    std::shared_ptr<const core::Plant> plant;
    try {
        plant = core::makePlant(s.plant, s.plantParams);
    } catch (const std::exception& e) {
        if (error) *error = QString::fromUtf8(e.what());
        return false;
    }
    QString why;
    const core::Scenario before = bridge_->scenario();
    if (!bridge_->load(s, &why)) {
        if (error) *error = why;
        return false;
    }
    plant_ = plant;
    const core::Scenario& sc = bridge_->scenario();
    const core::ControllerKind* kinds[2] = {&laneKind(sc, 0), &laneKind(sc, 1)};
    plots_->setLanes(*kinds[0], *kinds[1]);
    plots_->setPlant(plant_, sc.sim.ts, !sc.truePlant.ideal());
    reference_->plantLoaded(sc.plant);
    params_->setScenario(sc, plant_);
    realPlant_->loaded(plant_);
    params_->showError({});
    fuzzy_->setParams(sc.lanes[EditRouter::kFuzzyLane].params.fuzzy, sc.lanes[EditRouter::kFuzzyLane].params.sScale);
    // The fuzzy editor edits lane 2's fuzzy block: offered only while lane 2's controller reads it.
    const bool fuzzyRead = core::controllerReads(sc.lanes[EditRouter::kFuzzyLane].controller, "k1");
    if (QAction* a = action(QStringLiteral("actionFuzzyEditor")); a && a->isEnabled() != fuzzyRead) {
        if (!fuzzyRead && a->isChecked()) a->trigger();  // closes the editor
        a->setEnabled(fuzzyRead);
        a->setToolTip(fuzzyRead ? tr("Show the fuzzy block: memberships, output centres and the switching curve (F)")
                                : tr("Lane 2 holds %1, which has no fuzzy block").arg(laneName(*kinds[1])));
    }
    metrics_->setLanes(*kinds[0], *kinds[1]);
    metrics_->setPlant(plant_, sc.sim.ts);
    for (int lane = 0; lane < 2; ++lane) {
        views_[lane]->setTitle(laneName(*kinds[lane]));
        views_[lane]->setAccent(palette::laneColour(*kinds[lane]));
        views_[lane]->setPlant(plant_);
        views_[lane]->setSamplePeriod(sc.sim.ts);
    }
    kick_->setPlant(plant_);
    showInitialState();
    haveLatest_ = false;
    const QString qid = QString::fromStdString(sc.plant);
    actions_->checkPlant(qid);
    toolBar_->setPlant(qid);
    toolBar_->setDuration(sc.duration);
    applyDuration();
    bridge_->setRate(toolBar_->rate());
    actions_->showRunning(false);
    status_->showMessage(tr("Loaded: %1").arg(QString::fromStdString(std::string(plant_->displayName()))), 4000);
    tuning_->loaded(before);  // first: its undo snapshots the document's source as it was before
    document_->loaded(bridge_->scenario());
    return true;
}

void LabWindow::switchPlant(const QString& plantId)
{
    const bool wasRunning = actions_->run->isChecked();
    const QString id = QString::fromStdString(bridge_->scenario().plant);  // Cancel keeps it and its edits:
    if (!document_->maybeSave(prompts_)) return toolBar_->setPlant(id), actions_->checkPlant(id);
    core::Scenario s;
    try {
        s = LabDocument::defaultScenario(plantId);
    } catch (const std::exception& e) {
        refuse(QString::fromUtf8(e.what()));
        return;
    }
    QString error;
    if (!loadScenario(s, &error)) {
        refuse(error);
        return;
    }
    document_->setSource({}, {}, {});
    if (wasRunning) run();
}

void LabWindow::run()
{
    actions_->showRunning(true);
    replay_->followLive();
    bridge_->run();
}

void LabWindow::pause()
{
    actions_->showRunning(false);
    bridge_->pause();
}

void LabWindow::setRate(double rate)
{
    toolBar_->setRate(rate);
}

void LabWindow::applyDuration()
{
    if (actions_->duration->isChecked())
        bridge_->setDuration(toolBar_->duration());
    else
        bridge_->setDuration(std::nullopt);
    document_->setScenario(bridge_->scenario());
}

void LabWindow::onParamsApplied(int lane, const core::ControllerParams& p)
{
    // What the simulation holds now: the panel shows it, so the sliders show what runs.
    params_->showApplied(lane, p);
    if (lane != EditRouter::kFuzzyLane || fuzzy_->isDragging()) return;
    if (p.n != plant_->subsystems()) return;  // a report of the plant before a switch
    if (p.fuzzy.peaks != fuzzy_->params().peaks || p.fuzzy.centres != fuzzy_->params().centres ||
        p.fuzzy.k1 != fuzzy_->params().k1 || p.sScale != fuzzy_->sScale())
        fuzzy_->setParams(p.fuzzy, p.sScale);
}

void LabWindow::refuse(const QString& message)
{
    params_->showError(tr("Refused: %1").arg(message));
    params_->showHeld(bridge_->scenario().sim);  // back to the values the simulation holds
    const core::ControllerParams& fuzzyLane = bridge_->appliedParams(EditRouter::kFuzzyLane);
    if (fuzzyLane.n == plant_->subsystems()) fuzzy_->setParams(fuzzyLane.fuzzy, fuzzyLane.sScale);
    status_->showMessage(tr("Refused: %1").arg(message), 8000);
}

void LabWindow::accepted()
{
    params_->showError({});
    params_->showSimulation(bridge_->scenario().sim);
    document_->setScenario(bridge_->scenario());
}

void LabWindow::onFrame()
{
    QElapsedTimer t;
    t.start();
    const std::size_t n = bridge_->drain([this](const SamplePair& p) {
        for (int lane = 0; lane < 2; ++lane) {
            plots_->append(lane, p.lane[lane]);
            metrics_->add(lane, p.lane[lane]);
        }
        recorder_.add(p);
        latest_ = p;
        haveLatest_ = true;
    });
    if (n > 0) recorder_.flush();                        // one write per frame
    if (n > 0 && haveLatest_ && !replay_->scrubbed()) {  // a scrubbed pose stays until the run goes on
        for (int lane = 0; lane < 2; ++lane)
            views_[lane]->setState(latest_.lane[lane].x, latest_.lane[lane].control.u, latest_.lane[lane].t);
        fuzzy_->setLiveSurface(latest_.lane[EditRouter::kFuzzyLane].control.surfaces.Sn);
        status_->showTime(latest_.lane[0].t);  // every frame, with the animation
    }
    const bool replotted = plots_->refresh();
    status_->showFollowing(plots_->followingRun());
    if (metricsClock_.elapsed() >= kMetricsEveryMs) {
        metricsClock_.restart();
        metrics_->refresh();
        status_->showStatus(bridge_->status(), frameMsMean_);
        status_->showRecording(recorder_);
    }
    if (replotted || n > 0) {
        const double ms = static_cast<double>(t.nsecsElapsed()) * 1e-6;
        frameMsMean_ = frameMsMean_ <= 0.0 ? ms : 0.9 * frameMsMean_ + 0.1 * ms;
    }
}

void LabWindow::showHelp(const QString& page)
{
    if (!help_) {
        help_ = new HelpBrowser;  // a top-level window of its own, deleted with the lab window
        help_->setParent(this, Qt::Window);
        help_->setWindowTitle(tr("HSMC Lab — Help"));
        help_->resize(900, 720);
    }
    help_->showPage(page);
    help_->show();
    help_->raise();
    help_->activateWindow();
}

}  // namespace hsmc::ui
