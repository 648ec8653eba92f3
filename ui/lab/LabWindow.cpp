// SPDX-License-Identifier: MIT
#include "LabWindow.h"

#include "MetricsTable.h"
#include "ParameterPanel.h"
#include "ParameterSlider.h"
#include "PlotPanel.h"

#include "widgets/FuzzyEditor.h"
#include "widgets/HelpBrowser.h"
#include "widgets/PlantView.h"

#include "io/Preset.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDesktopServices>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUrl>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hsmc::ui {

namespace {
constexpr int kFrameMs = 25;          // 40 frames per second
constexpr int kMetricsEveryMs = 250;  // the table, four times a second
const double kRates[] = {0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 0.0};
const double kWindows[] = {2.0, 5.0, 10.0, 20.0, 60.0, 0.0};

QString rateText(double r)
{
    if (r <= 0.0) return QObject::tr("As fast as possible");
    return QStringLiteral("%1×").arg(r, 0, 'g', 3);
}
}  // namespace

LabWindow::LabWindow(const core::Scenario& initial, QWidget* parent) : QMainWindow(parent)
{
    setObjectName(QStringLiteral("labWindow"));
    setWindowTitle(tr("HSMC Lab — hierarchical sliding mode control"));
    prompts_.file = [this](const QString& title, const QString& filter, bool save, const QString& suggestion) {
        return save ? QFileDialog::getSaveFileName(this, title, suggestion, filter)
                    : QFileDialog::getOpenFileName(this, title, suggestion, filter);
    };
    prompts_.directory = [this](const QString& title) { return QFileDialog::getExistingDirectory(this, title); };
    prompts_.ask = [this](const QString& title, const QString& text, QMessageBox::StandardButtons buttons,
                          QMessageBox::StandardButton def) {
        return QMessageBox::question(this, title, text, buttons, def);
    };
    prompts_.warn = [this](const QString& title, const QString& text) { QMessageBox::warning(this, title, text); };
    prompts_.imageOptions = [this](ImageExportOptions& o, const QString& what) {
        ImageExportDialog d(o, what, this);
        if (d.exec() != QDialog::Accepted) return false;
        o = d.options();
        return true;
    };
    prompts_.openUrl = [](const QUrl& url) { QDesktopServices::openUrl(url); };
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
    baseFontPt_ = QApplication::font().pointSizeF();

    bridge_ = new SimulationBridge(this);
    plots_ = new PlotPanel(this);
    setCentralWidget(plots_);

    buildActions();
    buildDocks();
    buildToolBar();
    buildMenus();
    buildStatusBar();

    connect(bridge_, &SimulationBridge::cleared, this, [this] {
        plots_->clear();
        metrics_->clear();
        haveLatest_ = false;
        recorder_.start(bridge_->scenario());  // load or reset: a new recording
    });
    connect(bridge_, &SimulationBridge::editApplied, plots_, &PlotPanel::addMark);
    connect(bridge_, &SimulationBridge::editApplied, this,
            [this](double t, const QString& what) { recorder_.addEdit(t, what); });
    connect(bridge_, &SimulationBridge::statusChanged, this,
            [this](const BridgeStatus& s) { syncRunAction(s.running); });
    connect(bridge_, &SimulationBridge::stopped, this, [this](const QString& message) {
        syncRunAction(false);
        statusBar()->showMessage(message, 10000);
    });

    frame_ = new QTimer(this);
    frame_->setTimerType(Qt::PreciseTimer);
    connect(frame_, &QTimer::timeout, this, &LabWindow::onFrame);
    frame_->start(kFrameMs);
    metricsClock_.start();

    QString error;
    if (!loadScenario(initial, &error)) {
        statusBar()->showMessage(
            tr("Could not load the scenario: %1 — the paper's Pendubot is shown instead.").arg(error), 15000);
        loadScenario(core::Scenario::paper("pendubot"));
    }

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

void LabWindow::buildActions()
{
    auto make = [this](const QString& name, const QString& text, const QKeySequence& key, const QString& tip) {
        auto* a = new QAction(text, this);
        a->setObjectName(name);
        a->setShortcut(key);
        a->setToolTip(QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
        a->setStatusTip(tip);
        a->setShortcutContext(Qt::WindowShortcut);
        addAction(a);
        return a;
    };
    runAct_ =
        make(QStringLiteral("actionRun"), tr("&Run"), QKeySequence(Qt::Key_Space), tr("Run or pause both controllers"));
    runAct_->setCheckable(true);
    runAct_->setIcon(QIcon(QStringLiteral(":/icons/run.svg")));
    connect(runAct_, &QAction::triggered, this, [this](bool on) { on ? run() : pause(); });

    stepAct_ = make(QStringLiteral("actionStep"), tr("&Step one sample"), QKeySequence(Qt::Key_S),
                    tr("Advance exactly one control sample Ts, then pause"));
    stepAct_->setIcon(QIcon(QStringLiteral(":/icons/step.svg")));
    connect(stepAct_, &QAction::triggered, this, [this] {
        syncRunAction(false);
        bridge_->stepOnce();
    });

    resetAct_ = make(QStringLiteral("actionReset"), tr("R&eset"), QKeySequence(Qt::Key_R),
                     tr("Back to t = 0 and the initial state, same parameters"));
    resetAct_->setIcon(QIcon(QStringLiteral(":/icons/reset.svg")));
    connect(resetAct_, &QAction::triggered, bridge_, &SimulationBridge::reset);

    durationAct_ = make(QStringLiteral("actionDuration"), tr("Stop at a fixed &duration"), QKeySequence(Qt::Key_D),
                        tr("Stop by itself at the duration (otherwise run until paused)"));
    durationAct_->setCheckable(true);
    connect(durationAct_, &QAction::toggled, this, [this] { applyDuration(); });

    fasterAct_ = make(QStringLiteral("actionFaster"), tr("&Faster"), QKeySequence(Qt::Key_BracketRight),
                      tr("Next faster simulation rate"));
    slowerAct_ = make(QStringLiteral("actionSlower"), tr("S&lower"), QKeySequence(Qt::Key_BracketLeft),
                      tr("Next slower simulation rate"));
    fastestAct_ = make(QStringLiteral("actionFastest"), tr("As fast as &possible"), QKeySequence(tr("Ctrl+F")),
                       tr("Run without real-time pacing"));
    auto step = [this](int dir) {
        int i = rateBox_->currentIndex();
        const int last = static_cast<int>(std::size(kRates)) - 2;  // the last real-time rate
        i = i > last ? last : std::clamp(i + dir, 0, last);        // from "as fast as possible": 10×
        rateBox_->setCurrentIndex(i);
    };
    connect(fasterAct_, &QAction::triggered, this, [step] { step(+1); });
    connect(slowerAct_, &QAction::triggered, this, [step] { step(-1); });
    connect(fastestAct_, &QAction::triggered, this,
            [this] { rateBox_->setCurrentIndex(static_cast<int>(std::size(kRates)) - 1); });

    overlayAct_ = make(QStringLiteral("actionOverlay"), tr("&Overlay both controllers"), QKeySequence(Qt::Key_O),
                       tr("One plot per row with both controllers, instead of side by side"));
    overlayAct_->setCheckable(true);
    connect(overlayAct_, &QAction::toggled, plots_, &PlotPanel::setOverlay);

    resetZoomAct_ = make(QStringLiteral("actionResetZoom"), tr("Reset &zoom"), QKeySequence(Qt::Key_Z),
                         tr("Back to following the run after zooming or panning"));
    connect(resetZoomAct_, &QAction::triggered, plots_, &PlotPanel::resetZoom);

    presentationAct_ = make(QStringLiteral("actionPresentation"), tr("&Presentation mode"), QKeySequence(Qt::Key_F5),
                            tr("Larger fonts and thicker lines for a projector"));
    presentationAct_->setCheckable(true);
    connect(presentationAct_, &QAction::toggled, this, &LabWindow::setPresentation);

    plantGroup_ = new QActionGroup(this);
    int i = 0;
    for (const std::string& id : core::plantIds()) {
        const auto plant = core::makePlant(id);
        const QString qid = QString::fromStdString(id);
        auto* a =
            make(QStringLiteral("actionPlant_") + qid,
                 QString::fromUtf8(plant->displayName().data(), static_cast<qsizetype>(plant->displayName().size())),
                 QKeySequence(QStringLiteral("Ctrl+%1").arg(++i)), tr("Load this plant's paper case"));
        a->setCheckable(true);
        a->setData(qid);
        plantGroup_->addAction(a);
        connect(a, &QAction::triggered, this, [this, qid] { switchPlant(qid); });
    }
}

void LabWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    buildFileMenu(file);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    addAction(quit);

    QMenu* sim = menuBar()->addMenu(tr("&Simulation"));
    sim->addAction(runAct_);
    sim->addAction(stepAct_);
    sim->addAction(resetAct_);
    sim->addSeparator();
    sim->addAction(durationAct_);
    sim->addSeparator();
    sim->addAction(slowerAct_);
    sim->addAction(fasterAct_);
    sim->addAction(fastestAct_);
    sim->addSeparator();
    QMenu* plants = sim->addMenu(tr("&Plant"));
    plants->addActions(plantGroup_->actions());
    sim->addSeparator();
    buildReproduceAction(sim);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(overlayAct_);
    view->addAction(resetZoomAct_);
    view->addAction(presentationAct_);
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    struct Page {
        QString page, text;
        QKeySequence key;
    };
    const Page pages[] = {
        {QStringLiteral("method"), tr("The &method (HRSMC and HRFSMC)"), QKeySequence::HelpContents},
        {QStringLiteral("parameters"), tr("The &parameters"), QKeySequence(tr("Shift+F1"))},
        {QStringLiteral("class-demo"), tr("A &class demo, step by step"), QKeySequence(tr("Ctrl+F1"))},
        {QStringLiteral("figures"), tr("Reproducing the paper's &figures"), QKeySequence(tr("Alt+F1"))},
        {QStringLiteral("plants"), tr("The p&lants"), QKeySequence()}};
    for (const Page& p : pages) {
        QAction* a = help->addAction(p.text, this, [this, page = p.page] { showHelp(page); });
        a->setObjectName(QStringLiteral("actionHelp_") + p.page);
        a->setShortcut(p.key);
        addAction(a);
    }
    help->addSeparator();
    help->addAction(tr("&About HSMC Lab"), this, [this] {
        // The version is the CMake project's, set by main() as the application version.
        QMessageBox::about(this, tr("About HSMC Lab"),
                           tr("<b>HSMC Lab %1</b><br>Hierarchical robust (fuzzy) sliding mode control of "
                              "under-actuated plants, after Vu, Huang &amp; Tran, TELKOMNIKA 17(6), 2019."
                              "<p>MIT licence. Built with Qt %2; based in part on the work of the Qwt project.</p>")
                               .arg(QCoreApplication::applicationVersion(), QString::fromLatin1(qVersion())));
    });
}

void LabWindow::buildToolBar()
{
    QToolBar* bar = addToolBar(tr("Run"));
    bar->setObjectName(QStringLiteral("runToolBar"));
    bar->setMovable(false);
    bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    bar->addAction(runAct_);
    bar->addAction(stepAct_);
    bar->addAction(resetAct_);
    bar->addSeparator();

    bar->addWidget(new QLabel(tr(" Plant "), bar));
    plantBox_ = new QComboBox(bar);
    plantBox_->setObjectName(QStringLiteral("plantBox"));
    plantBox_->setFocusPolicy(Qt::ClickFocus);
    for (QAction* a : plantGroup_->actions()) plantBox_->addItem(a->text(), a->data());
    plantBox_->setToolTip(tr("Switch the plant (loads its paper case) — Ctrl+1 / Ctrl+2"));
    connect(plantBox_, &QComboBox::activated, this, [this](int i) { switchPlant(plantBox_->itemData(i).toString()); });
    bar->addWidget(plantBox_);
    bar->addSeparator();

    bar->addWidget(new QLabel(tr(" Rate "), bar));
    rateBox_ = new QComboBox(bar);
    rateBox_->setObjectName(QStringLiteral("rateBox"));
    rateBox_->setFocusPolicy(Qt::ClickFocus);
    for (double r : kRates) rateBox_->addItem(rateText(r), r);
    rateBox_->setCurrentIndex(3);
    rateBox_->setToolTip(
        tr("Simulated seconds per wall-clock second ([ slower, ] faster, Ctrl+F as fast as possible)"));
    connect(rateBox_, &QComboBox::currentIndexChanged, this,
            [this](int i) { bridge_->setRate(rateBox_->itemData(i).toDouble()); });
    bar->addWidget(rateBox_);

    auto* stopAt = new QCheckBox(tr("Stop at"), bar);
    stopAt->setObjectName(QStringLiteral("durationCheck"));
    stopAt->setFocusPolicy(Qt::ClickFocus);
    stopAt->setToolTip(durationAct_->toolTip());
    connect(stopAt, &QCheckBox::toggled, durationAct_, &QAction::setChecked);
    connect(durationAct_, &QAction::toggled, stopAt, &QCheckBox::setChecked);
    durationBox_ = new QDoubleSpinBox(bar);
    durationBox_->setObjectName(QStringLiteral("durationBox"));
    durationBox_->setRange(0.01, 36000.0);
    durationBox_->setDecimals(2);
    durationBox_->setSuffix(tr(" s"));
    durationBox_->setKeyboardTracking(false);
    durationBox_->setEnabled(false);
    connect(durationAct_, &QAction::toggled, durationBox_, &QWidget::setEnabled);
    connect(durationBox_, &QDoubleSpinBox::valueChanged, this, [this] { applyDuration(); });
    bar->addSeparator();
    bar->addWidget(stopAt);
    bar->addWidget(durationBox_);
    bar->addSeparator();

    bar->addWidget(new QLabel(tr(" Window "), bar));
    windowBox_ = new QComboBox(bar);
    windowBox_->setObjectName(QStringLiteral("windowBox"));
    windowBox_->setFocusPolicy(Qt::ClickFocus);
    for (double w : kWindows) windowBox_->addItem(w > 0 ? tr("last %1 s").arg(w) : tr("whole run"), w);
    windowBox_->setCurrentIndex(2);
    windowBox_->setToolTip(tr("Time axis: the last N seconds (scrolling) or the whole run (decimated)"));
    connect(windowBox_, &QComboBox::currentIndexChanged, this,
            [this](int i) { plots_->setWindow(windowBox_->itemData(i).toDouble()); });
    bar->addWidget(windowBox_);
    bar->addSeparator();
    bar->addAction(overlayAct_);
    bar->addAction(action(QStringLiteral("actionFuzzyEditor")));
    bar->addAction(resetZoomAct_);
    bar->addAction(presentationAct_);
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
    connect(params_, &ParameterPanel::parameterEdited, this, &LabWindow::onParameterEdited);
    connect(params_, &ParameterPanel::mismatchEdited, this, [this](Target t, core::MismatchTerm m) {
        bridge_->setMismatch(t, m);
        accepted();
    });
    connect(params_, &ParameterPanel::simulationEdited, this, &LabWindow::onSimulationEdited);

    // The fuzzy editor wants the full width (memberships beside the switching curve): a bottom
    // dock, shown with F (View menu, toolbar); in a scroll area so it never forces the window wider.
    fuzzy_ = new FuzzyEditor;
    fuzzy_->setObjectName(QStringLiteral("fuzzyEditor"));
    auto* fuzzyScroll = new QScrollArea;
    fuzzyScroll->setWidget(fuzzy_);
    fuzzyScroll->setWidgetResizable(true);
    fuzzyScroll->setFrameShape(QFrame::NoFrame);
    fuzzyScroll->setMinimumSize(260, 220);
    auto* fuzzyDock = new QDockWidget(tr("Fuzzy gain η(Sₙ) of HRFSMC — drag a ◆ to move a set"), this);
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
    connect(fuzzy_, &FuzzyEditor::paramsEdited, this, &LabWindow::onFuzzyEdited);

    // Right: the two animations side by side, the metrics below.
    auto* anim = new QWidget;
    auto* h = new QHBoxLayout(anim);
    h->setContentsMargins(2, 2, 2, 2);
    h->setSpacing(4);
    for (int lane = 0; lane < 2; ++lane) {
        views_[lane] = new PlantView(anim);
        views_[lane]->setObjectName(lane == 0 ? QStringLiteral("viewHrsmc") : QStringLiteral("viewHrfsmc"));
        views_[lane]->setTitle(lane == 0 ? QStringLiteral("HRSMC") : QStringLiteral("HRFSMC"));
        views_[lane]->setAccent(lane == 0 ? kHrsmcColour : kHrfsmcColour);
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
    QTimer::singleShot(0, this, [this, paramDock, animDock, metricsDock] {
        const int w = width();
        resizeDocks({paramDock, animDock}, {std::clamp(w * 2 / 9, 300, 400), std::clamp(w / 4, 300, 520)},
                    Qt::Horizontal);
        resizeDocks({animDock, metricsDock}, {height() * 50 / 100, height() * 35 / 100}, Qt::Vertical);
        resizeDocks({findChild<QDockWidget*>(QStringLiteral("fuzzyDock"))}, {height() * 36 / 100}, Qt::Vertical);
    });
}

void LabWindow::buildStatusBar()
{
    auto mk = [this](const QString& name, const QString& tip) {
        auto* l = new QLabel(this);
        l->setObjectName(name);
        l->setToolTip(tip);
        l->setMinimumWidth(90);
        l->setAlignment(Qt::AlignCenter);
        statusBar()->addPermanentWidget(l);
        return l;
    };
    timeLabel_ = mk(QStringLiteral("simTimeLabel"), tr("Simulated time"));
    rtfLabel_ =
        mk(QStringLiteral("rtfLabel"), tr("Measured real-time factor (simulated s per wall s) / requested rate"));
    droppedLabel_ = mk(QStringLiteral("droppedLabel"), tr("Samples dropped because the GUI fell behind"));
    frameLabel_ = mk(QStringLiteral("frameLabel"), tr("Mean time to drain and replot one frame"));
    recordLabel_ = mk(QStringLiteral("recordLabel"), RunRecorder::budgetText());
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
    if (!bridge_->load(s, &why)) {
        if (error) *error = why;
        return false;
    }
    plant_ = plant;
    const core::Scenario& sc = bridge_->scenario();
    plots_->setPlant(plant_, sc.sim.ts);
    params_->setScenario(sc, plant_);
    params_->showError({});
    fuzzy_->setParams(sc.lanes[1].params.fuzzy, sc.lanes[1].params.sScale);
    metrics_->setPlant(plant_, sc.sim.ts);
    for (PlantView* v : views_) {
        v->setPlant(plant_);
        v->setState(sc.x0, 0.0, 0.0);
    }
    haveLatest_ = false;
    const QString qid = QString::fromStdString(sc.plant);
    for (QAction* a : plantGroup_->actions()) a->setChecked(a->data().toString() == qid);
    {
        const QSignalBlocker b(plantBox_);
        plantBox_->setCurrentIndex(std::max(0, plantBox_->findData(qid)));
    }
    {
        const QSignalBlocker b(durationBox_);
        durationBox_->setValue(sc.duration);
    }
    applyDuration();
    bridge_->setRate(rateBox_->currentData().toDouble());
    syncRunAction(false);
    statusBar()->showMessage(
        tr("Loaded: %1")
            .arg(QString::fromUtf8(plant_->displayName().data(), static_cast<qsizetype>(plant_->displayName().size()))),
        4000);
    savedJson_ = io::presetToJson(sc);
    installPlotMenus();  // the plots were rebuilt
    updateModified();
    return true;
}

void LabWindow::switchPlant(const QString& plantId)
{
    const bool wasRunning = runAct_->isChecked();
    core::Scenario s;
    try {
        s = core::Scenario::paper(plantId.toStdString());
    } catch (const std::exception& e) {
        refuse(QString::fromUtf8(e.what()));
        return;
    }
    // The built-in preset of the plant's paper case, when there is one (same numbers, plus labels).
    for (const QString& path : io::builtInPresets()) {
        if (path.contains(plantId + QStringLiteral("-paper-k1-0.01"))) {
            const io::PresetResult r = io::loadPreset(path);
            if (r.ok()) s = *r.scenario;
            break;
        }
    }
    QString error;
    if (!loadScenario(s, &error)) {
        refuse(error);
        return;
    }
    setDocument({}, {}, {});
    if (wasRunning) run();
}

void LabWindow::run()
{
    syncRunAction(true);
    bridge_->run();
}

void LabWindow::pause()
{
    syncRunAction(false);
    bridge_->pause();
}

void LabWindow::setRate(double rate)
{
    for (int i = 0; i < rateBox_->count(); ++i)
        if (std::abs(rateBox_->itemData(i).toDouble() - rate) < 1e-9) rateBox_->setCurrentIndex(i);
}

void LabWindow::syncRunAction(bool running)
{
    const QSignalBlocker b(runAct_);
    runAct_->setChecked(running);
    runAct_->setText(running ? tr("&Pause") : tr("&Run"));
    runAct_->setIcon(QIcon(running ? QStringLiteral(":/icons/pause.svg") : QStringLiteral(":/icons/run.svg")));
}

void LabWindow::applyDuration()
{
    if (durationAct_->isChecked())
        bridge_->setDuration(durationBox_->value());
    else
        bridge_->setDuration(std::nullopt);
    updateModified();
}

void LabWindow::onParameterEdited(Target target, const QString& name, double value)
{
    QString error;
    if (!bridge_->setParameter(target, name.toStdString(), value, &error)) {
        refuse(error);
        return;
    }
    accepted();
    if (name == QStringLiteral("k1") || name == QStringLiteral("s_scale"))
        fuzzy_->setParams(bridge_->scenario().lanes[1].params.fuzzy, bridge_->scenario().lanes[1].params.sScale);
}

void LabWindow::onSimulationEdited(const core::SimulationConfig& config)
{
    const double oldTs = bridge_->scenario().sim.ts;
    QString error;
    if (!bridge_->setSimulation(config, &error)) {
        refuse(error);
        return;
    }
    accepted();
    if (std::abs(config.ts - oldTs) > 0.0) plots_->setSamplePeriod(config.ts);
}

void LabWindow::onFuzzyEdited(const core::FuzzyParams& fuzzy)
{
    // The fuzzy block is HRFSMC's; HRSMC's constant eta does not read it.
    QString error;
    if (!bridge_->setFuzzy(Target::Hrfsmc, fuzzy, &error)) {
        refuse(error);
        fuzzy_->setParams(bridge_->scenario().lanes[1].params.fuzzy, bridge_->scenario().lanes[1].params.sScale);
        return;
    }
    accepted();
}

void LabWindow::refuse(const QString& message)
{
    params_->showError(tr("Refused: %1").arg(message));
    params_->showScenario(bridge_->scenario());  // back to the values the simulation holds
    statusBar()->showMessage(tr("Refused: %1").arg(message), 8000);
}

void LabWindow::accepted()
{
    params_->showError({});
    params_->showScenario(bridge_->scenario());
    updateModified();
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
    if (n > 0) recorder_.flush();  // one write per frame
    if (n > 0 && haveLatest_) {
        for (int lane = 0; lane < 2; ++lane)
            views_[lane]->setState(latest_.lane[lane].x, latest_.lane[lane].control.u, latest_.lane[lane].t);
        fuzzy_->setLiveSurface(latest_.lane[1].control.surfaces.Sn);
    }
    const bool replotted = plots_->refresh();
    if (metricsClock_.elapsed() >= kMetricsEveryMs) {
        metricsClock_.restart();
        metrics_->refresh();
        const BridgeStatus& s = bridge_->status();
        timeLabel_->setText(tr("t = %1 s").arg(s.simTime, 0, 'f', 3));
        rtfLabel_->setText(s.running ? tr("RTF %1× / %2").arg(s.realTimeFactor, 0, 'f', 2).arg(rateText(s.rate))
                                     : tr("paused · %1").arg(rateText(s.rate)));
        droppedLabel_->setText(tr("dropped %1").arg(s.dropped));
        droppedLabel_->setStyleSheet(s.dropped > 0 ? QStringLiteral("color: #b00020;") : QString());
        frameLabel_->setText(tr("frame %1 ms").arg(frameMsMean_, 0, 'f', 1));
        if (!recorder_.error().isEmpty()) {
            recordLabel_->setText(tr("recording stopped"));
            recordLabel_->setToolTip(recorder_.error());
            recordLabel_->setStyleSheet(QStringLiteral("color: #b00020;"));
        } else if (recorder_.rolled()) {
            recordLabel_->setText(tr("CSV: last %1 s").arg(recorder_.lastTime() - recorder_.firstTime(), 0, 'f', 0));
            recordLabel_->setStyleSheet(QStringLiteral("color: #b06000; font-weight: bold;"));
        } else {
            recordLabel_->setText(tr("rec %1 s").arg(recorder_.lastTime(), 0, 'f', 1));
            recordLabel_->setStyleSheet(QString());
        }
    }
    if (replotted || n > 0) {
        const double ms = static_cast<double>(t.nsecsElapsed()) * 1e-6;
        frameMsMean_ = frameMsMean_ <= 0.0 ? ms : 0.9 * frameMsMean_ + 0.1 * ms;
    }
}

void LabWindow::setPresentation(bool on)
{
    QFont f = QApplication::font();
    f.setPointSizeF(on ? baseFontPt_ * 1.4 : baseFontPt_);
    QApplication::setFont(f);
    plots_->setPresentation(on);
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

void LabWindow::openPreset()
{
    if (!maybeSave()) return;
    const QString path = prompts_.file(tr("Open preset"), tr("HSMC Lab presets (*.json);;All files (*)"), false,
                                       QFileInfo(currentFile_).absolutePath());
    if (!path.isEmpty()) openPresetFile(path);
}

void LabWindow::closeEvent(QCloseEvent* event)
{
    if (!closing_ && !maybeSave()) {
        event->ignore();
        return;
    }
    saveSession();
    frame_->stop();
    bridge_->pause();
    if (help_) help_->close();
    event->accept();
}

}  // namespace hsmc::ui
