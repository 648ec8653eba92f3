#pragma once
// LabWindow: HSMC Lab's main window. HRSMC and HRFSMC run side by side on two copies of the same
// plant (SimulationBridge); the window shows their plots (PlotPanel), animations (PlantView),
// live metrics (MetricsTable), every tunable (ParameterPanel) and the fuzzy block (FuzzyEditor).
//
// GUI thread only. A QTimer frame (25 ms) drains the bridge's sample ring into the GUI-owned plot
// buffers and the metrics accumulators, feeds the animations the latest sample, and replots
// once. Edits go to the bridge, which applies them at the next step boundary; refused edits are
// shown in the parameter panel and the status bar.
#include "bridge/SimulationBridge.h"
#include "sim/Scenario.h"

#include <QElapsedTimer>
#include <QMainWindow>
#include <QPointer>

#include <memory>

class QAction;
class QActionGroup;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QTimer;

namespace hsmc::ui {

class FuzzyEditor;
class HelpBrowser;
class MetricsTable;
class ParameterPanel;
class PlantView;
class PlotPanel;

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
};

}  // namespace hsmc::ui
