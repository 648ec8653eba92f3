// SPDX-License-Identifier: MIT
#include "DataCursor.h"

#include "PlotPanel.h"
#include "PlotRows.h"

#include <QEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QPen>
#include <QTimer>

#include <qwt_picker_machine.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_picker.h>

#include <algorithm>

namespace hsmc::ui {

namespace {

// A picker that only follows the pointer (no selection, no tracker of its own: the readout is a
// label the cursor places, which draws its own background over the curves).
class CursorPicker : public QwtPlotPicker {
public:
    explicit CursorPicker(QWidget* canvas)
        : QwtPlotPicker(QwtAxis::XBottom, QwtAxis::YLeft, QwtPicker::NoRubberBand, QwtPicker::AlwaysOff, canvas)
    {
        setStateMachine(new QwtPickerTrackerMachine);
    }
};

QString unitText(const std::string& unit)
{
    return unit.empty() ? QString() : QLatin1Char(' ') + QString::fromStdString(unit);
}

}  // namespace

DataCursor::DataCursor(PlotPanel* plots, QObject* parent) : QObject(parent), plots_(plots)
{
    connect(plots_, &PlotPanel::plotsRebuilt, this, &DataCursor::rebuild);
    rebuild();
}

void DataCursor::rebuild()
{
    // Plots that are gone took their markers and pickers with them; a plot that stays gets new ones.
    for (Item& i : items_) {
        if (!i.plot) continue;
        delete i.picker;
        i.line->detach();
        delete i.line;
        i.plot->canvas()->removeEventFilter(this);
    }
    items_.clear();
    t_.reset();
    pinned_ = false;
    for (int r = 0; r < plots_->rowCount(); ++r) {
        for (int c = 0; c < 2; ++c) {
            QwtPlot* plot = plots_->plot(r, c);
            if (!plot) continue;
            Item item;
            item.plot = plot;
            item.row = r;
            item.line = new QwtPlotMarker;
            item.line->setLineStyle(QwtPlotMarker::VLine);
            item.line->setLinePen(QColor(0x44, 0x44, 0x44), 0.0, Qt::DashLine);
            item.line->setZ(50);
            item.line->setVisible(false);
            item.line->attach(plot);
            item.picker = new CursorPicker(plot->canvas());
            connect(item.picker, qOverload<const QPointF&>(&QwtPlotPicker::moved), this,
                    [this, r, plot, picker = item.picker](const QPointF& p) {
                        if (!pinned_) moveTo(p.x());
                        showLabel(plot, r, picker->trackerPosition());
                    });
            plot->canvas()->setMouseTracking(true);  // hover, not only drags
            plot->canvas()->installEventFilter(this);
            items_.push_back(item);
        }
    }
}

void DataCursor::showLabel(QwtPlot* plot, int row, const QPoint& at)
{
    if (!t_) return;
    if (!label_) {
        // A child of the panel, not of one canvas: a readout wider than a small plot still shows whole.
        label_ = new QLabel(plots_);
        label_->setObjectName(QStringLiteral("dataCursorReadout"));
        label_->setTextFormat(Qt::PlainText);
        label_->setAttribute(Qt::WA_TransparentForMouseEvents);
        label_->setStyleSheet(
            QStringLiteral("QLabel { background: rgba(255,255,255,235); color: #222; "
                           "border: 1px solid #888; border-radius: 3px; padding: 2px 4px; }"));
    }
    label_->setText(readout(row, *t_));
    label_->adjustSize();
    // Beside the pointer, on the side with room, inside the panel.
    const QPoint p = plot->canvas()->mapTo(plots_, at);
    const QSize sz = label_->size();
    int x = p.x() + 12, y = p.y() + 12;
    if (x + sz.width() > plots_->width()) x = p.x() - 12 - sz.width();
    if (y + sz.height() > plots_->height()) y = p.y() - 12 - sz.height();
    label_->move(std::clamp(x, 0, std::max(0, plots_->width() - sz.width())),
                 std::clamp(y, 0, std::max(0, plots_->height() - sz.height())));
    label_->show();
    label_->raise();
}

QString DataCursor::readout(int row, double t) const
{
    const std::vector<PlotRow>& rows = plots_->rows();
    if (row < 0 || row >= static_cast<int>(rows.size())) return {};
    QStringList lines{tr("t = %1 s").arg(t, 0, 'f', 3)};
    for (int lane = 0; lane < 2; ++lane) {
        const TraceBuffer& b = plots_->buffer(lane);
        QStringList values;
        for (const std::string& id : rows[static_cast<std::size_t>(row)].signalIds) {
            const int k = b.signalIndex(id);
            if (k < 0) continue;
            const core::SignalInfo& info = b.catalog()[static_cast<std::size_t>(k)];
            double tRow = 0.0, v = 0.0;
            if (!b.nearest(k, t, tRow, v)) continue;
            values << tr("%1 = %2%3").arg(signalSymbol(info), QString::number(v, 'g', 5), unitText(info.unit));
        }
        lines << (values.isEmpty() ? tr("%1: no sample here").arg(plots_->laneName(lane))
                                   : tr("%1: %2").arg(plots_->laneName(lane), values.join(QStringLiteral(", "))));
    }
    return lines.join(QLatin1Char('\n'));
}

void DataCursor::moveTo(double t)
{
    t_ = t;
    for (Item& i : items_) {
        if (!i.plot) continue;
        i.line->setXValue(t);
        i.line->setVisible(true);
    }
    plots_->requestReplot();
    emit moved(t);
}

void DataCursor::hide()
{
    if (label_) label_->hide();
    t_.reset();
    pinned_ = false;
    for (Item& i : items_)
        if (i.plot) i.line->setVisible(false);
    plots_->requestReplot();
}

bool DataCursor::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::Leave && !pinned_) {
        // Later, not now: a canvas also "leaves" while its plot is being destroyed (a plant
        // switch rebuilds the plots), when that plot's line is already gone.
        QTimer::singleShot(0, this, [this] {
            if (!pinned_) hide();
        });
    } else if (event->type() == QEvent::ToolTip && label_ && label_->isVisible()) {
        return true;  // the readout is what the pointer asks for here: the canvas's own tip would cover it
    } else if (event->type() == QEvent::MouseButtonPress) {
        pressedAt_ = static_cast<QMouseEvent*>(event)->position().toPoint();
    } else if (event->type() == QEvent::MouseButtonRelease) {
        // A click without a drag pins the line (or releases it); a drag is the zoomer's.
        const auto* e = static_cast<QMouseEvent*>(event);
        const bool click = (e->position().toPoint() - pressedAt_).manhattanLength() <= 3;
        if (click && e->button() == Qt::LeftButton && e->modifiers() == Qt::NoModifier && t_) pinned_ = !pinned_;
    }
    return QObject::eventFilter(watched, event);
}

}  // namespace hsmc::ui
