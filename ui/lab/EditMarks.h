// SPDX-License-Identifier: MIT
#pragma once
// EditMarks: the vertical marks on the plots' time axis where an edit took effect, one per edit
// and only in the columns of the lanes the edit changed (EditLanes.h: an HRSMC-only gain is not
// marked on HRFSMC, k1 and the fuzzy sets only on HRFSMC). The line goes down every row of its
// column; the label ("k = 3.88") sits at the foot of the top row's canvas and names only what
// changed in that column's lane.
//
// - A slider drag (or a drag in the fuzzy editor) is one edit: while the control is held (see
//   setHeld) the applied values gather into one mark that is drawn at the release, at the time
//   the drag's last value took effect; its tooltip says from which value to which.
// - Marks closer together than a label's width at the current zoom and window merge into one
//   ("k, eta +2": the first two names, then how many changes more), whose tooltip lists every edit with its
//   time and old → new values. The merge is made again at every draw, so zooming in separates
//   them again.
// - No label overlaps another or leaves the canvas: a label that would pass the right edge goes
//   to the left of its line, one that still collides goes a level up, and one with no room left
//   merges into the mark before it.
//
// The marks outlive the plots: setPlots() puts them on a new set of plots. At most 200 edits are
// kept (the oldest go). GUI thread only.
#include "sim/EventLog.h"
#include "sim/Scenario.h"

#include <QColor>
#include <QFont>
#include <QObject>
#include <QRectF>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

class QwtPlot;
class QwtScaleMap;

namespace hsmc::ui {

class EditMarks : public QObject {
    Q_OBJECT
public:
    explicit EditMarks(QObject* parent = nullptr);
    ~EditMarks() override;

    /// One mark as drawn in a column: its line at t (s, x pixel x), its label and the label's
    /// rectangle in canvas pixels, its tooltip, how many edits it stands for.
    struct View {
        double t = 0.0;
        double x = 0.0;
        QString label;
        QString toolTip;
        QRectF rect;
        int edits = 0;
    };
    /// Whether the user still holds the control of an edit (a slider, a fuzzy set).
    using Held = std::function<bool()>;

    /// The plots to mark, row by row, two columns (lane 0, lane 1); the first row carries the
    /// labels. The old plots' items must already be gone with their plots.
    void setPlots(std::vector<std::vector<QwtPlot*>> rows);
    /// The scenario whose values the edits start from (the tooltips' old values) and whose lanes'
    /// controllers say which parameters a lane reads. Call on every load and reset.
    void setBaseline(const core::Scenario& s);
    /// Both lanes in the first column (overlay): every edit there, named with its lane.
    void setOverlay(bool on);
    void setLaneNames(const QString& left, const QString& right);
    void setHeld(Held held) { held_ = std::move(held); }
    [[nodiscard]] const Held& held() const { return held_; }

    /// An edit the simulation applied at t (s). Returns false when nothing is to be marked (no
    /// lane changed, or no plot).
    bool add(double t, const core::Event& e);
    /// The user let go of the control: the drag's edit is drawn.
    void release();
    /// Drops every mark.
    void clear();
    /// Edits marked (a drag counts once, from its release).
    [[nodiscard]] int count() const;
    /// Edits marked in a column's lane.
    [[nodiscard]] int count(int column) const;

    /// The marks of a column as they are drawn for this time scale and canvas (pixels); the
    /// tooltips only when asked for (a draw does not need them).
    [[nodiscard]] std::vector<View> layout(int column, const QwtScaleMap& xMap, const QRectF& canvas,
                                           bool withToolTips = true) const;
    /// layout() without tooltips, made once per column for all the rows of a frame.
    [[nodiscard]] const std::vector<View>& drawLayout(int column, const QwtScaleMap& xMap, const QRectF& canvas) const;
    /// The same on the column's top plot as it is now on screen.
    [[nodiscard]] std::vector<View> views(int column) const;

    /// Thicker lines and larger labels on a projector.
    void setPresentation(bool on)
    {
        presentation_ = on;
        ++revision_;
    }
    /// The labels' font.
    void setLabelFont(const QFont& font)
    {
        font_ = font;
        ++revision_;
    }
    [[nodiscard]] const QFont& labelFont() const { return font_; }
    [[nodiscard]] bool presentation() const { return presentation_; }
    [[nodiscard]] static QColor colour();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Change {
        QString name, before, after;
    };
    struct Edit {
        double t = 0.0;
        std::uint32_t lanes = 0;         // bit c: marked in column c
        std::vector<Change> changes[2];  // per lane: only what that lane reads
        bool open = false;               // a drag still held: not drawn yet
        qint64 released = -1;            // ms (monotonic) when its drag was let go
    };
    struct Cluster {
        std::vector<const Edit*> edits;
        QStringList names;  // the first two names of its changes
        int items = 0;      // its changes (an edit of both lanes once in the overlay)
    };
    void join(Cluster& c, const Edit* e, int column) const;
    [[nodiscard]] bool shown(const Edit& e, int column) const;
    [[nodiscard]] QString labelOf(const Cluster& c, int column) const;
    [[nodiscard]] QString toolTipOf(const Cluster& c, int column) const;
    [[nodiscard]] QString changesText(const Edit& e, int lane) const;
    [[nodiscard]] Edit makeEdit(double t, const core::Event& e, std::uint32_t lanes);
    static void mergeInto(Edit& into, const Edit& more);
    void replot();

    std::vector<std::vector<QwtPlot*>> rows_;
    std::deque<Edit> edits_;
    core::Scenario baseline_;
    core::ControllerParams known_[2];
    core::SimulationConfig knownSim_;
    core::TruePlant knownTruth_;
    std::shared_ptr<const core::Plant> plant_;  // the baseline's, for the kicks' marks
    QString laneNames_[2];
    Held held_;
    QFont font_;
    bool overlay_ = false;
    bool presentation_ = false;
    std::uint64_t revision_ = 0;  // bumped by every change of what a layout shows
    struct Cache {
        std::uint64_t revision = ~std::uint64_t{0};
        double s1 = 0, s2 = 0, p1 = 0, p2 = 0;
        QRectF canvas;
        std::vector<View> views;
    };
    mutable Cache cache_[2];
};

}  // namespace hsmc::ui
