// SPDX-License-Identifier: MIT
#pragma once
// DataCursor: the plots' data cursor. Hovering over any plot shows, beside the pointer, t and the
// value of every curve of that row for both controllers (the samples nearest to that t, from the
// plot memory), and a vertical line at the same t across every plot of the grid, so a transient
// can be read off both columns at once. The line goes when the pointer leaves the plots; a click
// pins it (the readout then stays at that t) until the next click. GUI thread only.
//
// Each plot gets a QwtPlotPicker that follows the pointer (no selection: the zoomer keeps the
// drag) and a QwtPlotMarker line; both are rebuilt with the plots. The readout is one QLabel with
// its own background, over the plot panel (Qwt's tracker text drew no background here).
#include <QObject>
#include <QPoint>
#include <QPointer>
#include <QString>

#include <optional>
#include <vector>

class QLabel;
class QwtPlot;
class QwtPlotMarker;
class QwtPlotPicker;

namespace hsmc::ui {

class PlotPanel;

class DataCursor : public QObject {
    Q_OBJECT
public:
    explicit DataCursor(PlotPanel* plots, QObject* parent = nullptr);

    /// The readout for a row at time t: "t = 1.234 s", then one line per controller with each of
    /// the row's signals ("HRSMC  x₁ = 0.01234 rad"); a controller with no sample near t says so.
    [[nodiscard]] QString readout(int row, double t) const;
    /// Puts the line at t on every plot (what hovering does).
    void moveTo(double t);
    /// Removes the line.
    void hide();
    /// Where the line is; nullopt when hidden.
    [[nodiscard]] std::optional<double> time() const { return t_; }
    [[nodiscard]] bool pinned() const { return pinned_; }

signals:
    void moved(double t);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void rebuild();
    void showLabel(QwtPlot* plot, int row, const QPoint& at);

    PlotPanel* plots_;
    struct Item {
        QPointer<QwtPlot> plot;
        QwtPlotMarker* line = nullptr;    // owned by the plot
        QwtPlotPicker* picker = nullptr;  // owned by the canvas
        int row = 0;
    };
    std::vector<Item> items_;
    std::optional<double> t_;
    bool pinned_ = false;
    QPoint pressedAt_;
    QPointer<QLabel> label_;  // the readout beside the pointer (a child of the plot panel)
};

}  // namespace hsmc::ui
