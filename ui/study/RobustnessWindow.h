// SPDX-License-Identifier: MIT
#pragma once
// RobustnessWindow: the lab's Robustness window (Tools ▸ Robustness study…), non-modal.
//
// A study (StudyForm: a grid of one or two axes, or Monte-Carlo draws) on a base scenario — the
// lab's current one, or a study file's — runs on worker threads (StudyJob) while the lab's live
// simulation goes on. Grid: three maps side by side (RobustnessMaps) fill coarse to fine
// (core::coarseToFine, so a whole coarse picture comes first); Monte-Carlo: the distributions of
// settling time and RMS u (DistributionsView). Beside them the summary (StudySummaryPanel); under
// them the progress with cells done, the time left and Cancel. Clicking a map cell loads that
// exact scenario (core::cellScenario) into the lab and runs it (Host::loadAndRun: one undoable
// load, like any other). Files: Open… (a study file or a built-in one), Save study…, Export maps
// (PNG/SVG), Export table (the runs as CSV).
//
// The window knows the lab only through Host, so it builds (and is tested) without it. GUI thread only.
#include "study/StudyRunner.h"

#include <QString>
#include <QWidget>

#include <functional>
#include <vector>

class QLabel;
class QProgressBar;
class QPushButton;
class QStackedWidget;
class QToolButton;

namespace hsmc::ui {

class DistributionsView;
class RobustnessMaps;
class StudyForm;
class StudyJob;
class StudySummaryPanel;

class RobustnessWindow : public QWidget {
    Q_OBJECT
public:
    struct Host {
        /// The lab's scenario now (the base of a study started from the lab).
        std::function<core::Scenario()> scenario;
        /// Loads s into the lab as one undoable step and runs it; what: words for the lab's title
        /// ("pendubot-map-16x16, cell 37"). False with *error when refused.
        std::function<bool(const core::Scenario& s, const QString& what, QString* error)> loadAndRun;
        /// A file to open (save = false) or write; empty when cancelled.
        std::function<QString(const QString& title, const QString& filter, bool save, const QString& suggestion)> file;
        /// A failure the user must see.
        std::function<void(const QString& title, const QString& text)> warn;
        /// Shows a help page ("robustness").
        std::function<void(const QString& page)> help;
    };

    explicit RobustnessWindow(Host host, QWidget* parent = nullptr);
    ~RobustnessWindow() override;

    /// The lab's current scenario becomes the base (the form keeps what it varies).
    void useLabScenario();
    /// Opens a study file (a path or ":/studies/…"); false (with a warning) when refused.
    bool openStudy(const QString& path);
    /// Shows a study (its base, form and metric).
    void setStudy(const core::StudySpec& spec, core::StudyMetric metric);
    /// Runs the study the form shows; false (with the reason in the window) when it is not valid.
    bool runStudy();
    void cancel();
    bool saveStudy(const QString& path);
    bool exportMaps(const QString& path);
    bool exportTable(const QString& path);

    /// The study of the last run: what the maps, the table and a clicked cell refer to (the form
    /// may show another one meanwhile).
    [[nodiscard]] const core::StudySpec& study() const { return running_; }
    /// The base the form's study starts from (the lab's scenario or a study file's).
    [[nodiscard]] const core::Scenario& base() const { return base_; }
    [[nodiscard]] const std::vector<core::CellResult>& results() const { return results_; }
    [[nodiscard]] bool isRunning() const;
    // The parts, for the tests.
    [[nodiscard]] StudyForm* form() const { return form_; }
    [[nodiscard]] RobustnessMaps* maps() const { return maps_; }
    [[nodiscard]] DistributionsView* distributions() const { return distributions_; }
    [[nodiscard]] StudySummaryPanel* summary() const { return summary_; }
    [[nodiscard]] StudyJob* job() const { return job_; }
    [[nodiscard]] QPushButton* runButton() const { return run_; }
    [[nodiscard]] QPushButton* cancelButton() const { return cancel_; }
    [[nodiscard]] QProgressBar* progressBar() const { return progress_; }
    [[nodiscard]] QLabel* messageLabel() const { return message_; }

signals:
    /// The study ended (cancelled = false: every cell ran).
    void studyFinished(bool cancelled);

protected:
    void closeEvent(QCloseEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    QWidget* buildToolBar();
    void showBase();
    void onResults(const std::vector<core::CellResult>& batch);
    void onProgress(std::size_t done, std::size_t total, double eta);
    void onFinished(bool cancelled);
    void loadCell(std::size_t index);
    void openDialog();
    void showMessage(const QString& text, bool error = false);
    void followFont();

    Host host_;
    core::Scenario base_;
    QString baseName_;  // where the base came from, for people
    std::string name_, description_;
    core::StudySpec running_;
    std::vector<core::CellResult> results_;
    StudyForm* form_ = nullptr;
    QStackedWidget* views_ = nullptr;
    RobustnessMaps* maps_ = nullptr;
    DistributionsView* distributions_ = nullptr;
    StudySummaryPanel* summary_ = nullptr;
    StudyJob* job_ = nullptr;
    QLabel* baseLabel_ = nullptr;
    QLabel* message_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QPushButton* run_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QToolButton* open_ = nullptr;
};

}  // namespace hsmc::ui
