// SPDX-License-Identifier: MIT
#pragma once
// TuneConvergencePlot: the best cost so far against the evaluation number, one point per
// evaluation, growing while a tuning runs (logarithmic cost axis while every cost is > 0: a
// fall's penalty and a good cost differ by orders of magnitude). GUI thread only.
#include "tune/Tuner.h"

#include <qwt_plot.h>

#include <vector>

class QwtPlotCurve;

namespace hsmc::ui {

class TuneConvergencePlot : public QwtPlot {
    Q_OBJECT
public:
    explicit TuneConvergencePlot(QWidget* parent = nullptr);

    void clear();
    /// Appends the evaluations (in order, following those already shown).
    void addEvaluations(const std::vector<core::TuneEvaluation>& batch);
    [[nodiscard]] QwtPlotCurve* curve() const { return curve_; }

private:
    QwtPlotCurve* curve_ = nullptr;
    std::vector<double> x_, y_;
    bool log_ = true;
};

}  // namespace hsmc::ui
