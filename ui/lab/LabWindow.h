// SPDX-License-Identifier: MIT
#pragma once
// LabWindow: HSMC Lab's main window. HRSMC and HRFSMC run side by side on two copies of the same
// plant (SimulationBridge); the window shows their plots (PlotPanel), animations (PlantView),
// live metrics (MetricsTable), every tunable (ParameterPanel) and the fuzzy block (FuzzyEditor).
//
// GUI thread only. A QTimer frame (25 ms) drains the bridge's sample ring into the GUI-owned plot
// buffers and the metrics accumulators, feeds the animations the latest sample, and replots
// once. Edits go to the bridge, which applies them at the next step boundary; refused edits are
// shown in the parameter panel and the status bar.
//
// Files (LabWindowFiles.cpp): presets (File ▸ Open / Save / Save As / Built-in presets), the
// session (QSettings: the scenario, geometry and docks, plot options — restored by
// startSession()), an autosave of an edited scenario every few seconds (AppDataLocation,
// QSaveFile) offered back after a run that did not exit cleanly, the run recording exported as
// CSV (RunRecorder), image export of a plot or the dashboard (PlotExport) and the paper
// reproduction (hsmc-cli reproduce in a QProcess). Every dialog goes through prompts(), so a
// test can answer it.
#include "PlotExport.h"
#include "RunRecorder.h"

#include "bridge/SimulationBridge.h"
#include "io/Preset.h"
#include "sim/Scenario.h"

#include <QByteArray>
#include <QElapsedTimer>
#include <QMainWindow>
#include <QMessageBox>
#include <QPointer>

#include <functional>
#include <memory>

class QAction;
class QActionGroup;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QProcess;
class QProgressDialog;
class QTimer;
class QUrl;
class QwtPlot;

namespace hsmc::ui {

class FuzzyEditor;
class HelpBrowser;
class MetricsTable;
class ParameterPanel;
class PlantView;
class PlotPanel;

/// The window's dialogs as replaceable functions (defaults: the real dialogs).
struct LabPrompts {
    /// A file to open (save = false) or write; empty when cancelled. suggestion: a path or name.
    std::function<QString(const QString& title, const QString& filter, bool save, const QString& suggestion)> file;
    /// A folder (for the paper reproduction); empty when cancelled.
    std::function<QString(const QString& title)> directory;
    /// A question; returns the button pressed.
    std::function<QMessageBox::StandardButton(const QString& title, const QString& text,
                                              QMessageBox::StandardButtons buttons,
                                              QMessageBox::StandardButton defaultButton)>
        ask;
    /// A failure the user must see.
    std::function<void(const QString& title, const QString& text)> warn;
    /// The image export size and resolution; false when cancelled.
    std::function<bool(ImageExportOptions& options, const QString& what)> imageOptions;
    /// Opens a file or folder in the desktop's viewer.
    std::function<void(const QUrl& url)> openUrl;
};

class LabWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit LabWindow(const core::Scenario& initial, QWidget* parent = nullptr);
    ~LabWindow() override;

    /// Loads a scenario (plant, parameters, x0, settings); false with *error when refused.
    bool loadScenario(const core::Scenario& s, QString* error = nullptr);
    /// Loads the paper case of a plant ("pendubot", "cart-double-pendulum"), keeping the run state.
    void switchPlant(const QString& plantId);
    void run();
    void pause();
    void setRate(double rate);  ///< 0 = as fast as possible

    // ---- files (LabWindowFiles.cpp) ----
    /// Restores the last session from QSettings (geometry, docks, plot options and, when
    /// restoreScenario, the scenario), offers an autosave left by a run that did not exit cleanly,
    /// starts the autosave and marks the session unclean until closeEvent. Call once, before show.
    void startSession(bool restoreScenario);
    /// Loads a preset file; on failure warns (naming the field) and changes nothing.
    bool openPresetFile(const QString& path);
    /// Saves the scenario as a preset; false (with a warning) on failure.
    bool savePresetAs(const QString& path);
    bool save();  ///< to the current file, or asks for one
    /// The current run as CSV; false (with a warning) on failure.
    bool exportRunCsv(const QString& path);
    bool exportPlotImage(QwtPlot* plot, const QString& path, const ImageExportOptions& options);
    bool exportDashboardImage(const QString& path, const ImageExportOptions& options);
    /// The visible plots of the dashboard in their grid positions.
    [[nodiscard]] QList<DashboardCell> dashboardCells() const;
    [[nodiscard]] LabPrompts& prompts() { return prompts_; }
    [[nodiscard]] const RunRecorder& recorder() const { return recorder_; }
    [[nodiscard]] QString currentFile() const { return currentFile_; }
    /// Where the autosave goes (AppDataLocation/autosave.json).
    [[nodiscard]] static QString autosavePath();
    void setAutosaveInterval(int ms);
    /// The context menu of a plot (export); shown on Ctrl+right-click or the Menu key.
    [[nodiscard]] QMenu* plotMenu(QwtPlot* plot);

    // The parts, for the tests.
    [[nodiscard]] SimulationBridge* bridge() const { return bridge_; }
    [[nodiscard]] PlotPanel* plots() const { return plots_; }
    [[nodiscard]] ParameterPanel* parameters() const { return params_; }
    [[nodiscard]] FuzzyEditor* fuzzyEditor() const { return fuzzy_; }
    [[nodiscard]] MetricsTable* metrics() const { return metrics_; }
    [[nodiscard]] QAction* action(const QString& name) const;
    /// Mean time of the last frames' drain + replot, ms.
    [[nodiscard]] double meanFrameMs() const { return frameMsMean_; }

protected:
    void closeEvent(QCloseEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void buildActions();
    void buildMenus();
    void buildToolBar();
    void buildDocks();
    void buildStatusBar();
    void onFrame();
    void onParameterEdited(Target target, const QString& name, double value);
    void onSimulationEdited(const core::SimulationConfig& config);
    void onFuzzyEdited(const core::FuzzyParams& fuzzy);
    void refuse(const QString& message);
    void accepted();
    void applyDuration();
    void setPresentation(bool on);
    void showHelp(const QString& page);
    void openPreset();
    void syncRunAction(bool running);
    // files (LabWindowFiles.cpp)
    void buildFileMenu(QMenu* file);
    void buildReproduceAction(QMenu* sim);
    void installPlotMenus();
    void setDocument(const QString& path, const QString& name, const QString& description);
    void updateModified();
    void updateTitle();
    void autosave();
    void saveSession();
    bool maybeSave();  ///< false: the user cancelled
    void openPresetFromCsv();
    void exportRunCsvDialog();
    void exportPlotDialog(QwtPlot* plot);
    void exportDashboardDialog();
    void reproduceDialog();
    void reproduceFinished(const QString& outDir, int exitCode, bool crashed, const QString& log);
    [[nodiscard]] QString plotName(QwtPlot* plot) const;

    SimulationBridge* bridge_ = nullptr;
    std::shared_ptr<const core::Plant> plant_;
    PlotPanel* plots_ = nullptr;
    ParameterPanel* params_ = nullptr;
    FuzzyEditor* fuzzy_ = nullptr;
    MetricsTable* metrics_ = nullptr;
    PlantView* views_[2] = {nullptr, nullptr};
    QPointer<HelpBrowser> help_;
    QTimer* frame_ = nullptr;

    QAction* runAct_ = nullptr;
    QAction* stepAct_ = nullptr;
    QAction* resetAct_ = nullptr;
    QAction* durationAct_ = nullptr;
    QAction* overlayAct_ = nullptr;
    QAction* resetZoomAct_ = nullptr;
    QAction* presentationAct_ = nullptr;
    QAction* fasterAct_ = nullptr;
    QAction* slowerAct_ = nullptr;
    QAction* fastestAct_ = nullptr;
    QActionGroup* plantGroup_ = nullptr;
    QComboBox* plantBox_ = nullptr;
    QComboBox* rateBox_ = nullptr;
    QComboBox* windowBox_ = nullptr;
    QDoubleSpinBox* durationBox_ = nullptr;
    QLabel* timeLabel_ = nullptr;
    QLabel* rtfLabel_ = nullptr;
    QLabel* droppedLabel_ = nullptr;
    QLabel* frameLabel_ = nullptr;

    bool haveLatest_ = false;
    SamplePair latest_{};
    QElapsedTimer metricsClock_;
    double frameMsMean_ = 0.0;
    double baseFontPt_ = 0.0;

    // files
    LabPrompts prompts_;
    RunRecorder recorder_;
    QLabel* recordLabel_ = nullptr;
    QTimer* autosaveTimer_ = nullptr;
    QString currentFile_;   // the preset file Save writes to; empty: none yet
    QString documentName_;  // the preset's name, for the title
    QString documentDescription_;
    QByteArray savedJson_;  // presetToJson of the scenario as last loaded or saved
    QByteArray autosavedJson_;
    bool sessionStarted_ = false;
    bool closing_ = false;
    ImageExportOptions imageOptions_;
    QPointer<QProcess> reproduce_;
    QPointer<QProgressDialog> reproduceProgress_;
};

}  // namespace hsmc::ui
