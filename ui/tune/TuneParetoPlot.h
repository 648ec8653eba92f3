// SPDX-License-Identifier: MIT
#pragma once
// TuneParetoPlot: NSGA-II's two objectives, one dot per evaluation (grey), the non-dominated ones
// so far highlighted and joined (pagmo's non_dominated_front_2d over what has been evaluated), and
// the point chosen ringed. A click on the canvas picks the nearest front point within a few pixels
// (pointClicked). The scales fit the evaluations that did not fall. GUI thread only.
#include "tune/Tuner.h"

#include <qwt_plot.h>

#include <QPointF>
#include <QString>

#include <optional>
#include <vector>

class QwtPlotCurve;

namespace hsmc::ui {

class TuneParetoPlot : public QwtPlot {
    Q_OBJECT
public:
    explicit TuneParetoPlot(QWidget* parent = nullptr);

    /// Empties the plot; the axes name the two objectives.
    void clear(const QString& first, const QString& second);
    void addEvaluations(const std::vector<core::TuneEvaluation>& batch);
    /// The indices of the front (ordered by the first objective).
    [[nodiscard]] const std::vector<std::size_t>& front() const { return front_; }
    /// Rings evaluation index (nullopt: none).
    void setSelected(std::optional<std::size_t> index);
    /// The front point nearest to a canvas position, within 8 pixels.
    [[nodiscard]] std::optional<std::size_t> frontPointAt(const QPointF& canvasPos) const;
    /// Where evaluation index is drawn on the canvas (for the tests' clicks).
    [[nodiscard]] QPointF canvasPosition(std::size_t index) const;
    [[nodiscard]] QwtPlotCurve* allCurve() const { return all_; }
    [[nodiscard]] QwtPlotCurve* frontCurve() const { return frontCurve_; }

signals:
    void pointClicked(std::size_t index);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void refresh();

    QwtPlotCurve* all_ = nullptr;
    QwtPlotCurve* frontCurve_ = nullptr;
    QwtPlotCurve* chosen_ = nullptr;
    std::vector<std::vector<double>> points_;  // per evaluation: its two objectives
    std::vector<bool> failed_;                 // per evaluation: a run of it fell or diverged
    std::vector<std::size_t> front_;
    std::optional<std::size_t> selected_;
};

}  // namespace hsmc::ui
