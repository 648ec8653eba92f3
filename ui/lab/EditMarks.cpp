// SPDX-License-Identifier: MIT
#include "EditMarks.h"

#include <qwt_plot.h>
#include <qwt_plot_marker.h>
#include <qwt_text.h>

#include <cmath>

namespace hsmc::ui {

namespace {
constexpr int kMaxMarks = 200;
constexpr double kMarkMergeSeconds = 0.3;
const QColor kMarkColour{0x6a, 0x3d, 0x9a};
}  // namespace

EditMarks::~EditMarks() = default;  // the markers belong to their plots

void EditMarks::setPlots(std::vector<std::vector<QwtPlot*>> rows)
{
    rows_ = std::move(rows);
    for (Mark& m : marks_) {
        m.markers.clear();  // deleted with the old plots
        draw(m);
    }
}

void EditMarks::draw(Mark& m)
{
    QFont f = baseFont_;
    f.setPointSizeF(presentation_ ? 12.0 : 8.0);
    for (std::size_t r = 0; r < rows_.size(); ++r) {
        for (QwtPlot* p : rows_[r]) {
            auto* mk = new QwtPlotMarker(m.what);
            mk->setLineStyle(QwtPlotMarker::VLine);
            mk->setLinePen(kMarkColour, presentation_ ? 2.0 : 1.0, Qt::DashLine);
            mk->setXValue(m.t);
            mk->setZ(30);
            if (r == 0) {
                QwtText label(m.what);
                label.setFont(f);
                label.setColor(kMarkColour);
                label.setBackgroundBrush(QColor(255, 255, 255, 220));
                mk->setLabel(label);
                mk->setLabelAlignment(Qt::AlignRight | Qt::AlignBottom);
                mk->setLabelOrientation(Qt::Horizontal);
            }
            mk->attach(p);
            m.markers.push_back(mk);
        }
    }
}

bool EditMarks::add(double t, const QString& what)
{
    if (rows_.empty()) return false;
    for (auto it = marks_.rbegin(); it != marks_.rend(); ++it) {
        if (it->what == what && std::abs(it->t - t) < kMarkMergeSeconds) {
            it->t = t;
            for (QwtPlotMarker* mk : it->markers) mk->setXValue(t);
            return true;
        }
        if (t - it->t > kMarkMergeSeconds) break;
    }
    if (static_cast<int>(marks_.size()) >= kMaxMarks) {
        for (QwtPlotMarker* mk : marks_.front().markers) delete mk;  // detaches itself
        marks_.erase(marks_.begin());
    }
    marks_.push_back(Mark{t, what, {}});
    draw(marks_.back());
    return true;
}

void EditMarks::clear()
{
    for (Mark& m : marks_)
        for (QwtPlotMarker* mk : m.markers) delete mk;  // detaches itself
    marks_.clear();
}

void EditMarks::setLabelFont(const QFont& font)
{
    for (const Mark& m : marks_) {
        for (QwtPlotMarker* mk : m.markers) {
            QwtText label = mk->label();
            label.setFont(font);
            mk->setLabel(label);
        }
    }
}

}  // namespace hsmc::ui
