// SPDX-License-Identifier: MIT
#pragma once
// TuneWindow: the lab's Tune window (Tools ▸ Tune gains…), non-modal.
//
// The form (TuneForm: the same choices as `hsmc-cli tune`) on a base — the lab's scenario when the
// window opens or "From the lab" is pressed. Run tunes on a worker thread (TuneJob) while the lab's
// live simulation goes on: a progress bar, Cancel, the best cost so far against the evaluation
// number (TuneConvergencePlot) and, for NSGA-II, every evaluation's two objectives with the front
// highlighted (TuneParetoPlot). The chosen point — the best at the end, or a front point clicked,
// while it runs too — shows in the panel (TunePointPanel); Apply loads its gains into the lab's
// lane of that controller as one undoable edit (Host::apply), the lane's other parameters as they are.
//
// The window knows the lab only through Host, so it builds (and is tested) without it. GUI thread only.
#include "tune/Tuner.h"

#include <QString>
#include <QWidget>

#include <functional>
#include <optional>
#include <vector>

class QLabel;
class QProgressBar;
class QPushButton;

namespace hsmc::ui {

class TuneConvergencePlot;
class TuneForm;
class TuneJob;
class TuneParetoPlot;
class TunePointPanel;

class TuneWindow : public QWidget {
    Q_OBJECT
public:
    struct Host {
        /// The lab's scenario now (the base, and what Apply edits).
        std::function<core::Scenario()> scenario;
        /// Applies target's parameters as one undoable edit named text; false with *error when refused.
        std::function<bool(const core::Scenario& target, const QString& text, QString* error)> apply;
        /// Shows a help page ("tuning").
        std::function<void(const QString& page)> help;
    };

    explicit TuneWindow(Host host, QWidget* parent = nullptr);
    ~TuneWindow() override;

    /// The lab's current scenario becomes the base (the form keeps its choices).
    void useLabScenario();
    /// Runs the tuning the form shows; false (with the reason in the window) when it is not valid.
    bool runTuning();
    void cancel();
    /// Chooses evaluation index of the last tuning, finished or still running (the panel shows
    /// it; Apply applies it).
    void choose(std::size_t index);
    /// Loads the chosen evaluation's gains into the lab's lane; false (with the reason) when refused.
    bool apply();

    [[nodiscard]] bool isRunning() const;
    /// The last tuning's result (nullopt before one ended, or when it was refused).
    [[nodiscard]] const std::optional<core::TuneResult>& result() const;
    /// The setup of the last run (what result refers to).
    [[nodiscard]] const core::TuneSetup& running() const { return running_; }
    [[nodiscard]] std::optional<std::size_t> chosen() const { return chosen_; }
    /// The last tuning's evaluations: the result's, or those delivered so far while it runs.
    [[nodiscard]] const std::vector<core::TuneEvaluation>& evaluations() const;
    // The parts, for the tests.
    [[nodiscard]] TuneForm* form() const { return form_; }
    [[nodiscard]] TuneJob* job() const { return job_; }
    [[nodiscard]] TuneConvergencePlot* convergence() const { return convergence_; }
    [[nodiscard]] TuneParetoPlot* pareto() const { return pareto_; }
    [[nodiscard]] TunePointPanel* point() const { return point_; }
    [[nodiscard]] QPushButton* runButton() const { return run_; }
    [[nodiscard]] QPushButton* cancelButton() const { return cancel_; }
    [[nodiscard]] QPushButton* applyButton() const { return apply_; }
    [[nodiscard]] QProgressBar* progressBar() const { return progress_; }
    [[nodiscard]] QLabel* messageLabel() const { return message_; }

signals:
    /// The tuning ended (cancelled: stopped early; error: refused, nothing to apply).
    void tuningFinished(bool cancelled);

protected:
    void closeEvent(QCloseEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    void onFinished(bool cancelled, const QString& error);
    void showMessage(const QString& text, bool error = false);
    void followFont();

    Host host_;
    core::TuneSetup running_;
    std::vector<std::string> parameters_;     // the running setup's TuneSpace::parameterNames
    std::vector<core::TuneEvaluation> live_;  // delivered so far (the result's once it ended)
    std::optional<std::size_t> chosen_;
    TuneForm* form_ = nullptr;
    TuneJob* job_ = nullptr;
    TuneConvergencePlot* convergence_ = nullptr;
    TuneParetoPlot* pareto_ = nullptr;
    TunePointPanel* point_ = nullptr;
    QLabel* baseLabel_ = nullptr;
    QLabel* message_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QPushButton* run_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QPushButton* apply_ = nullptr;
};

}  // namespace hsmc::ui
