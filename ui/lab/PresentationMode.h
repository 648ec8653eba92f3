// SPDX-License-Identifier: MIT
#pragma once
// PresentationMode: the lab's projector layout (F5, View ▸ Presentation mode).
//
// On: the window goes full screen; the parameter, metrics and fuzzy docks hide (F6 brings the
// parameters and the metrics back and hides them again); the animation dock takes about 40 % of
// the width beside the plots, its two views one above the other; the toolbar keeps what a demo
// needs (run, step, reset, plant, rate, presentation) so it fits 1024 px; the application font
// and every plot text are 1.5 × the normal size, lines thicker; the keyboard tunes the
// parameters (ParameterTuner: Tab, Up / Down) with the value shown large over the plots.
// Off: exactly the layout before (QMainWindow::saveState / restoreState, the geometry, the
// window state, the fonts). normalGeometry() / normalState() are that layout while on, for the
// session file. GUI thread only.
#include <QByteArray>
#include <QObject>
#include <QRect>

class QAction;
class QBoxLayout;
class QDockWidget;
class QMainWindow;

namespace hsmc::ui {

class LabToolBar;
class ParameterPanel;
class ParameterTuner;
class PlotPanel;

class PresentationMode : public QObject {
    Q_OBJECT
public:
    /// window: the lab window (its docks are found by object name: parametersDock, metricsDock,
    /// fuzzyDock, animationDock); toggle: the checkable F5 action, kept in step with setActive.
    PresentationMode(QMainWindow* window, LabToolBar* toolBar, PlotPanel* plots, ParameterPanel* params,
                     QAction* toggle);
    ~PresentationMode() override;

    void setActive(bool on);
    [[nodiscard]] bool active() const { return active_; }
    /// The factor on the normal font size while active.
    static constexpr double kFontScale = 1.5;
    /// Checkable (F6): the parameter and metrics docks shown in presentation mode.
    [[nodiscard]] QAction* panelsAction() const { return panels_; }
    [[nodiscard]] ParameterTuner* tuner() const { return tuner_; }
    /// The layout to keep in the session: the one before presentation mode while it is on.
    [[nodiscard]] QByteArray normalGeometry() const;
    [[nodiscard]] QByteArray normalState() const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void enter();
    void leave();
    void sizeAnimation();
    void showPanels(bool on);

    QMainWindow* window_;
    LabToolBar* toolBar_;
    PlotPanel* plots_;
    QAction* toggle_;
    QAction* panels_ = nullptr;
    ParameterTuner* tuner_ = nullptr;
    QDockWidget* animation_ = nullptr;
    QBoxLayout* views_ = nullptr;  // the animation's two views
    QByteArray geometry_, state_;
    QRect rect_;
    Qt::WindowStates windowState_;
    double basePt_ = 0.0;
    bool active_ = false;
};

}  // namespace hsmc::ui
