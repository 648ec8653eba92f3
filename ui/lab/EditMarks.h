// SPDX-License-Identifier: MIT
#pragma once
// EditMarks: the vertical marks on the plots' time axis where an edit took effect ("c1 = 5"),
// one per edit on every plot, labelled on the top row. Marks with the same label within 0.3 s
// of each other (a slider drag) collapse into one; at most 200 are kept (the oldest go). The
// marks outlive the plots: setPlots() puts them on a new set of plots. GUI thread only.
#include <QFont>
#include <QString>

#include <vector>

class QwtPlot;
class QwtPlotMarker;

namespace hsmc::ui {

class EditMarks {
public:
    EditMarks() = default;
    EditMarks(const EditMarks&) = delete;
    EditMarks& operator=(const EditMarks&) = delete;
    ~EditMarks();

    /// The plots to mark, row by row (the first row's marks carry the label). The old plots'
    /// markers must already be gone with their plots; the marks are drawn again on these.
    void setPlots(std::vector<std::vector<QwtPlot*>> rows);
    /// A mark at t (s); returns false when there is no plot to mark.
    bool add(double t, const QString& what);
    /// Drops every mark.
    void clear();
    [[nodiscard]] int count() const { return static_cast<int>(marks_.size()); }

    /// Thicker lines and larger labels for new marks on a projector.
    void setPresentation(bool on) { presentation_ = on; }
    /// The font of the existing marks' labels.
    void setLabelFont(const QFont& font);
    /// The font new labels start from (its size is set by the presentation mode).
    void setBaseFont(const QFont& font) { baseFont_ = font; }

private:
    struct Mark {
        double t;
        QString what;
        std::vector<QwtPlotMarker*> markers;
    };
    void draw(Mark& m);

    std::vector<std::vector<QwtPlot*>> rows_;
    std::vector<Mark> marks_;
    QFont baseFont_;
    bool presentation_ = false;
};

}  // namespace hsmc::ui
