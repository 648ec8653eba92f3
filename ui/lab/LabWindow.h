// SPDX-License-Identifier: MIT
#pragma once
// LabWindow: HSMC Lab's main window. Two controllers (lanes; HRSMC | HRFSMC by default) run side
// by side on two copies of the same plant (SimulationBridge); the window shows their plots
// (PlotPanel), animations (PlantView), live metrics (MetricsTable), every tunable
// (ParameterPanel) and the fuzzy block (FuzzyEditor).
//
// The window is the layout and the frame: a QTimer frame (25 ms) drains the bridge's sample ring
// into the GUI-owned plot buffers, the metrics accumulators and the run's recording, feeds the
// animations the latest sample, and replots once. Everything else lives in a class of its own,
// which the window builds and wires:
// - LabActions (actions and menus), LabToolBar, LabStatusBar;
// - EditRouter (the panels' edits to the bridge; refusals back to the panel), and the
//   parameters the simulation reports as applied (paramsApplied, AppliedParamsFilter) shown in
//   the panels;
// - LabDocument (the file, unsaved edits, the session, the autosave);
// - LabTuning (undo/redo of every edit, Revert to preset, the failure banner and its restore);
// - ReferenceRun (the run kept as a reference at a reset, a load or on G: the plots' pale ghost
//   and its whole-run measures in the metrics table);
// - LabExporter (CSV and images), PlotContextMenu (the plots' menu); the paper's reproduction is ui/report's
// ReproductionDialog. Every dialog goes through prompts(), so a test can answer it. GUI thread only.
#include "LabDocument.h"
#include "LabExporter.h"
#include "LabPrompts.h"
#include "PlotContextMenu.h"
#include "PlotExport.h"
#include "PlotPanel.h"
#include "RunRecorder.h"

#include "bridge/SimulationBridge.h"
#include "sim/Scenario.h"

#include <QElapsedTimer>
#include <QMainWindow>
#include <QPointer>

#include <memory>

class QAction;
class QMenu;
class QTimer;
class QwtPlot;

namespace hsmc::ui {

class AppliedParamsFilter;
class DataCursor;
class EditRouter;
class FuzzyEditor;
class HelpBrowser;
class LabActions;
class ReplayBar;
class RealPlant;
class RestoreOfferBar;
class LabTuning;
class LabStatusBar;
class KickControl;
class LabToolBar;
class MetricsTable;
class ParameterPanel;
class PlantView;
class PresentationMode;
class ReferenceRun;
class RobustnessWindow;
class TuneWindow;

class LabWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit LabWindow(const core::Scenario& initial, QWidget* parent = nullptr);
    ~LabWindow() override;

    /// Loads a scenario (plant, parameters, x0, settings); false with *error when refused.
    bool loadScenario(const core::Scenario& s, QString* error = nullptr);
    /// Loads a plant's default preset (the first built-in preset that declares this plant id, else
    /// its paper case), keeping the run state.
    void switchPlant(const QString& plantId);
    /// Lane `lane` (0 or 1) holds controller `controller` (a ControllerKind id) from now on: one
    /// undoable edit (LanePicker::switched; the run starts again from x0). False with *error when
    /// refused (an unknown id, no such lane).
    bool setLaneController(int lane, const QString& controller, QString* error = nullptr);
    void run();
    void pause();
    void setRate(double rate);  ///< 0 = as fast as possible

    // ---- files (LabDocument, LabExporter) ----
    /// Restores the last session from QSettings (geometry, docks, plot options and, when
    /// restoreScenario, the scenario), offers an autosave left by a run that did not exit cleanly,
    /// starts the autosave and marks the session unclean until closeEvent. Call once, before show.
    /// offerWithoutBlocking: the autosave is offered in a bar over the plots (RestoreOfferBar)
    /// rather than by a question, so a run started from the command line goes on meanwhile.
    void startSession(bool restoreScenario, bool offerWithoutBlocking = false);
    /// The bar that offers an autosave back (hidden when there is no offer).
    [[nodiscard]] RestoreOfferBar* restoreOfferBar() const { return restoreOffer_; }
    /// The plots' data cursor (hover: t and every curve's value, a line across all plots).
    [[nodiscard]] DataCursor* dataCursor() const { return cursor_; }
    /// The time slider over the recorded run (scrub, play back, continue from here).
    [[nodiscard]] ReplayBar* replayBar() const { return replay_; }
    /// Loads a preset file; on failure warns (naming the field) and changes nothing.
    bool openPresetFile(const QString& path) { return document_->openFile(path, prompts_); }
    /// Saves the scenario as a preset; false (with a warning) on failure.
    bool savePresetAs(const QString& path) { return document_->saveAs(path, prompts_); }
    bool save() { return document_->save(prompts_); }  ///< to the current file, or asks for one
    /// The current run as CSV; false (with a warning) on failure.
    bool exportRunCsv(const QString& path) { return exporter_->exportRunCsv(path); }
    /// The current run as a preset (its starting values and its events); false (with a warning) on failure.
    bool saveRunAsPreset(const QString& path) { return exporter_->saveRunAsPreset(path); }
    bool exportPlotImage(QwtPlot* plot, const QString& path, const ImageExportOptions& options)
    {
        return exporter_->exportPlotImage(plot, path, options);
    }
    bool exportDashboardImage(const QString& path, const ImageExportOptions& options)
    {
        return exporter_->exportDashboardImage(path, options);
    }
    /// The visible plots of the dashboard in their grid positions.
    [[nodiscard]] QList<DashboardCell> dashboardCells() const { return plots_->dashboardCells(); }
    [[nodiscard]] LabPrompts& prompts() { return prompts_; }
    [[nodiscard]] const RunRecorder& recorder() const { return recorder_; }
    [[nodiscard]] QString currentFile() const { return document_->file(); }
    /// Where the autosave goes (AppDataLocation/autosave.json).
    [[nodiscard]] static QString autosavePath() { return LabDocument::autosavePath(); }
    void setAutosaveInterval(int ms) { document_->setAutosaveInterval(ms); }
    /// The context menu of a plot (export); shown on Ctrl+right-click or the Menu key.
    [[nodiscard]] QMenu* plotMenu(QwtPlot* plot) { return plotMenus_->menuFor(plot); }

    // The parts, for the tests.
    [[nodiscard]] SimulationBridge* bridge() const { return bridge_; }
    [[nodiscard]] PlotPanel* plots() const { return plots_; }
    [[nodiscard]] ParameterPanel* parameters() const { return params_; }
    [[nodiscard]] FuzzyEditor* fuzzyEditor() const { return fuzzy_; }
    [[nodiscard]] MetricsTable* metrics() const { return metrics_; }
    [[nodiscard]] LabDocument* document() const { return document_; }
    [[nodiscard]] PresentationMode* presentation() const { return presentation_; }
    /// Undo history, last upright settings, the failure banner.
    [[nodiscard]] LabTuning* tuning() const { return tuning_; }
    /// The reference run (the pale "ghost" of a run kept for comparison).
    [[nodiscard]] ReferenceRun* reference() const { return reference_; }
    [[nodiscard]] RealPlant* realPlant() const { return realPlant_; }
    [[nodiscard]] QAction* action(const QString& name) const;
    /// Tools ▸ Robustness study…: shows the Robustness window (made on first use, non-modal).
    RobustnessWindow* showRobustness();
    /// Tools ▸ Tune gains…: shows the Tune window (made on first use, non-modal).
    TuneWindow* showTune();
    /// Mean time of the last frames' drain + replot, ms.
    [[nodiscard]] double meanFrameMs() const { return frameMsMean_; }

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void buildDocks();
    void wireActions();
    void wireFiles();
    void onFrame();
    void showInitialState();
    void onParamsApplied(int lane, const core::ControllerParams& params);
    void refuse(const QString& message);
    void accepted();
    void applyDuration();
    void showHelp(const QString& page);

    SimulationBridge* bridge_ = nullptr;
    std::shared_ptr<const core::Plant> plant_;
    PlotPanel* plots_ = nullptr;
    ParameterPanel* params_ = nullptr;
    FuzzyEditor* fuzzy_ = nullptr;
    MetricsTable* metrics_ = nullptr;
    PlantView* views_[2] = {nullptr, nullptr};
    QPointer<HelpBrowser> help_;
    QPointer<RobustnessWindow> robustness_;
    QPointer<TuneWindow> tune_;
    QTimer* frame_ = nullptr;

    LabPrompts prompts_;
    LabActions* actions_ = nullptr;
    LabToolBar* toolBar_ = nullptr;
    KickControl* kick_ = nullptr;
    LabStatusBar* status_ = nullptr;
    EditRouter* edits_ = nullptr;
    LabTuning* tuning_ = nullptr;
    RealPlant* realPlant_ = nullptr;
    AppliedParamsFilter* applied_ = nullptr;
    LabDocument* document_ = nullptr;
    RestoreOfferBar* restoreOffer_ = nullptr;
    DataCursor* cursor_ = nullptr;
    ReplayBar* replay_ = nullptr;
    LabExporter* exporter_ = nullptr;
    PlotContextMenu* plotMenus_ = nullptr;
    RunRecorder recorder_;

    bool haveLatest_ = false;
    SamplePair latest_{};
    QElapsedTimer metricsClock_;
    double frameMsMean_ = 0.0;
    PresentationMode* presentation_ = nullptr;
    ReferenceRun* reference_ = nullptr;
};

}  // namespace hsmc::ui
