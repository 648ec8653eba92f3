// SPDX-License-Identifier: MIT
#pragma once
// RobustnessMaps: a grid study's three maps side by side — lane 0 | lane 1 | the paired
// difference lane 1 − lane 0 (HRSMC | HRFSMC | difference by default). The two lane maps share
// one colour range, so one colour means one value on both; the difference has its own. Hovering
// a computed cell shows its values and every lane's metrics in a tool tip; clicking one emits
// cellClicked. While a grid runs, a cell not run yet shows the coarse cell at the corner of its
// block, so the whole picture is there from the first cells on and sharpens. GUI thread only.
#include "study/StudyRunner.h"

#include <QWidget>

#include <array>
#include <cstddef>
#include <map>
#include <vector>

class QLabel;

namespace hsmc::ui {

class StudyMapPlot;

class RobustnessMaps : public QWidget {
    Q_OBJECT
public:
    explicit RobustnessMaps(QWidget* parent = nullptr);

    void setStudy(const core::StudySpec& spec, core::StudyMetric metric);
    void setMetric(core::StudyMetric metric);
    /// A batch of finished cells (any order); the maps repaint once for the batch.
    void addResults(const std::vector<core::CellResult>& cells);
    void clearResults();
    /// The three maps, left to right (null before the first setStudy).
    [[nodiscard]] const std::array<StudyMapPlot*, 3>& maps() const { return maps_; }
    /// The tool tip text of cell index ("" when it is not computed).
    [[nodiscard]] QString cellText(std::size_t index) const;

signals:
    void cellClicked(std::size_t index);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void shareRange();
    /// Adds to shown a stand-in for every cell not run yet (see the definition).
    void fillGaps(std::vector<core::CellResult>& shown) const;
    /// Larger grids skip the stand-ins (their cost per batch would grow with the grid).
    static constexpr std::size_t kMaxFilledCells = 128 * 128;

    core::StudySpec spec_;
    std::array<StudyMapPlot*, 3> maps_{};
    core::StudyMetric metric_ = core::StudyMetric::SettlingTime;
    bool haveStudy_ = false;
    QLabel* placeholder_ = nullptr;  // until the first study
    std::map<std::size_t, core::CellResult> results_;
};

}  // namespace hsmc::ui
