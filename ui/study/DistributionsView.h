// SPDX-License-Identifier: MIT
#pragma once
// DistributionsView: a Monte-Carlo study's results as distributions — histograms of the settling
// time and of the RMS of u over the last second, one plot each, the two controllers overlaid in
// their colours (palette::laneColour). Runs that never settled or did not reach their duration
// have no value and are counted under the plot instead. GUI thread only.
#include "study/StudyRunner.h"

#include <QWidget>

#include <array>
#include <vector>

class QwtPlot;
class QwtPlotHistogram;

namespace hsmc::ui {

class DistributionsView : public QWidget {
    Q_OBJECT
public:
    explicit DistributionsView(QWidget* parent = nullptr);

    void setStudy(const core::StudySpec& spec);
    /// Every result so far (the histograms are rebuilt from all of them).
    void setResults(const std::vector<core::CellResult>& results);
    [[nodiscard]] QwtPlot* plot(int which) const { return plots_[static_cast<std::size_t>(which)]; }
    /// The histogram of lane `lane` in plot `which` (0: settling time, 1: RMS u).
    [[nodiscard]] QwtPlotHistogram* histogram(int which, int lane) const;

private:
    static constexpr core::StudyMetric kMetrics[2] = {core::StudyMetric::SettlingTime,
                                                      core::StudyMetric::RmsULastSecond};
    core::StudySpec spec_;
    std::array<QwtPlot*, 2> plots_{};
    std::array<std::array<QwtPlotHistogram*, 2>, 2> hist_{};
};

}  // namespace hsmc::ui
