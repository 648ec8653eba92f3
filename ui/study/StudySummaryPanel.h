// SPDX-License-Identifier: MIT
#pragma once
// StudySummaryPanel: a study's results in a few numbers (core::summarise) — per controller the
// success rate with its Wilson 95 % interval and the median of the chosen metric; McNemar's p
// for the paired successes; the median paired difference (lane 1 − lane 0) with Wilcoxon's p.
// GUI thread only.
#include "study/StudyStats.h"

#include <QWidget>

class QLabel;

namespace hsmc::ui {

class StudySummaryPanel : public QWidget {
    Q_OBJECT
public:
    explicit StudySummaryPanel(QWidget* parent = nullptr);
    void setStudy(const core::StudySpec& spec);
    void setMetric(core::StudyMetric metric);
    void setResults(const std::vector<core::CellResult>& results);
    [[nodiscard]] QString text() const;

private:
    void show();
    core::StudySpec spec_;
    core::StudyMetric metric_ = core::StudyMetric::SettlingTime;
    std::vector<core::CellResult> results_;
    QLabel* label_ = nullptr;
};

}  // namespace hsmc::ui
