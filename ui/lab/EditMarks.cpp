// SPDX-License-Identifier: MIT
#include "EditMarks.h"

#include "EditLanes.h"

#include "sim/EventEdits.h"
#include "sim/KickPulse.h"

#include <QElapsedTimer>
#include <QEvent>
#include <QFontMetricsF>
#include <QHelpEvent>
#include <QLocale>
#include <QPainter>
#include <QStringList>
#include <QToolTip>

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_item.h>
#include <qwt_scale_map.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

namespace hsmc::ui {

namespace {
constexpr std::size_t kMaxEdits = 200;
// Values of a drag that the simulation reports after the release still belong to the drag.
constexpr qint64 kAfterReleaseMs = 1000;
constexpr double kPad = 3.0;  // text to label border, px
constexpr double kGap = 3.0;  // line to label, label to label, px
constexpr int kMaxLevels = 3;
constexpr int kMaxToolTipLines = 24;

qint64 nowMs()
{
    static QElapsedTimer clock = [] {
        QElapsedTimer c;
        c.start();
        return c;
    }();
    return clock.elapsed();
}

QString shortNumber(const QString& text, int precision)
{
    bool ok = false;
    const double v = text.toDouble(&ok);
    return ok ? QString::number(v, 'g', precision) : text;
}

bool sameValue(const QString& a, const QString& b)
{
    bool okA = false, okB = false;
    const double x = a.toDouble(&okA), y = b.toDouble(&okB);
    return okA && okB ? x == y : a == b;
}

QString simValue(const core::SimulationConfig& c, const core::TruePlant& truth, const std::string& name)
{
    const std::string v = core::valueOf(c, name);
    return QString::fromStdString(v != "?" ? v : core::valueOf(truth, name));  // else the true plant's
}

QString paramValue(const core::ControllerParams& p, const std::string& name)
{
    if (name == "mismatch") return QString::fromUtf8(core::toString(p.mismatch).data());
    if (const auto v = core::getParameter(p, name)) return QString::number(*v, 'g', QLocale::FloatingPointShortest);
    return QStringLiteral("?");
}

// One item per plot: the lines of its column's marks, and on the top row their labels.
class MarkItem final : public QwtPlotItem {
public:
    MarkItem(const EditMarks* owner, int column, bool labels) : owner_(owner), column_(column), labels_(labels)
    {
        setZ(30);
        setItemAttribute(QwtPlotItem::Legend, false);
        setItemAttribute(QwtPlotItem::AutoScale, false);
    }
    [[nodiscard]] int rtti() const override { return QwtPlotItem::Rtti_PlotUserItem + 0x6d6b; }

    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap&, const QRectF& canvas) const override
    {
        const std::vector<EditMarks::View>& views = owner_->drawLayout(column_, xMap, canvas);
        if (views.empty()) return;
        painter->save();
        QPen pen(EditMarks::colour(), owner_->presentation() ? 2.0 : 1.0, Qt::DashLine);
        painter->setPen(pen);
        for (const EditMarks::View& v : views)
            painter->drawLine(QPointF(v.x, canvas.top()), QPointF(v.x, canvas.bottom()));
        if (labels_) {
            painter->setFont(owner_->labelFont());
            for (const EditMarks::View& v : views) {
                painter->setPen(QPen(EditMarks::colour(), 1.0));
                painter->setBrush(QColor(255, 255, 255, 230));
                painter->drawRect(v.rect);
                painter->drawText(v.rect, Qt::AlignCenter, v.label);
            }
        }
        painter->restore();
    }

private:
    const EditMarks* owner_;
    int column_;
    bool labels_;
};
}  // namespace

EditMarks::EditMarks(QObject* parent) : QObject(parent)
{
    laneNames_[0] = QStringLiteral("HRSMC");
    laneNames_[1] = QStringLiteral("HRFSMC");
}

EditMarks::~EditMarks() = default;  // the items belong to their plots

QColor EditMarks::colour()
{
    return {0x6a, 0x3d, 0x9a};
}

void EditMarks::setPlots(std::vector<std::vector<QwtPlot*>> rows)
{
    rows_ = std::move(rows);
    for (std::size_t r = 0; r < rows_.size(); ++r) {
        for (std::size_t c = 0; c < rows_[r].size() && c < 2; ++c) {
            QwtPlot* p = rows_[r][c];
            (new MarkItem(this, static_cast<int>(c), r == 0))->attach(p);
            if (r == 0) p->canvas()->installEventFilter(this);
        }
    }
}

void EditMarks::setBaseline(const core::Scenario& s)
{
    baseline_ = s;
    knownSim_ = s.sim;
    knownTruth_ = s.truePlant;
    try {  // the kicks' marks name the joints as the plant does
        plant_ = core::makePlant(s.plant, s.plantParams);
    } catch (const std::invalid_argument&) {
        plant_.reset();
    }
    for (std::size_t i = 0; i < 2; ++i) known_[i] = i < s.lanes.size() ? s.lanes[i].params : core::ControllerParams{};
}

void EditMarks::setOverlay(bool on)
{
    overlay_ = on;
    ++revision_;
}

void EditMarks::setLaneNames(const QString& left, const QString& right)
{
    ++revision_;
    laneNames_[0] = left;
    laneNames_[1] = right;
}

EditMarks::Edit EditMarks::makeEdit(double t, const core::Event& e, std::uint32_t lanes)
{
    Edit out;
    out.t = t;
    out.lanes = lanes;
    for (int lane = 0; lane < 2; ++lane) {
        if (!(lanes & (1u << lane))) continue;
        if (e.kind == core::EventKind::Kick) {
            // Where and how hard, as the plant names its joints ("joint 2: 0.1 N·m for 0.05 s").
            out.changes[lane].push_back({tr("kick"),
                                         {},
                                         plant_ ? QString::fromStdString(core::kickText(e, *plant_))
                                                : QStringLiteral("joint=%1").arg(e.joint)});
            continue;
        }
        const std::string& controller =
            static_cast<std::size_t>(lane) < baseline_.lanes.size() ? baseline_.lanes[lane].controller : std::string();
        for (const core::Assignment& a : e.changes) {
            if (e.lanes != 0 && !core::controllerReads(controller, a.name)) continue;
            const QString was =
                e.lanes == 0 ? simValue(knownSim_, knownTruth_, a.name) : paramValue(known_[lane], a.name);
            out.changes[lane].push_back(
                {parameterSymbol(QString::fromStdString(a.name)), was, QString::fromStdString(a.value)});
        }
    }
    // The values from now on: the next edit's old values. (A kick is no edit: it is refused here.)
    if (e.kind == core::EventKind::Edit && baseline_.lanes.size() >= 2) {
        std::vector<core::ControllerParams> lanesNow(baseline_.lanes.size());
        for (std::size_t i = 0; i < lanesNow.size(); ++i) lanesNow[i] = i < 2 ? known_[i] : baseline_.lanes[i].params;
        if (!core::applyEdit(e, std::span<core::ControllerParams>(lanesNow), knownSim_, knownTruth_))
            for (std::size_t i = 0; i < 2; ++i) known_[i] = lanesNow[i];
    }
    return out;
}

void EditMarks::mergeInto(Edit& into, const Edit& more)
{
    into.t = more.t;  // marked where the last value took effect
    into.lanes |= more.lanes;
    for (int lane = 0; lane < 2; ++lane) {
        for (const Change& c : more.changes[lane]) {
            auto it = std::find_if(into.changes[lane].begin(), into.changes[lane].end(),
                                   [&c](const Change& x) { return x.name == c.name; });
            if (it == into.changes[lane].end())
                into.changes[lane].push_back(c);
            else
                it->after = c.after;
        }
    }
}

bool EditMarks::add(double t, const core::Event& e)
{
    const std::uint32_t lanes = baseline_.lanes.size() >= 2 ? changedLanes(e, baseline_) & 3u : 0u;
    Edit edit = makeEdit(t, e, lanes);
    if (lanes == 0 || rows_.empty()) return false;
    const bool holding = held_ && held_();
    if (!edits_.empty() && edits_.back().open && !holding) {
        // The drag's control was let go without a release() (or before this report): it is over.
        edits_.back().open = false;
        edits_.back().released = nowMs();
    }
    if (!edits_.empty()) {
        Edit& last = edits_.back();
        // A late value of the drag moves only the names the drag moved, and none of them back to
        // where the drag started (that is an undo or a revert: an edit of its own).
        auto sameDrag = [&] {
            for (int lane = 0; lane < 2; ++lane)
                for (const Change& c : edit.changes[lane]) {
                    auto it = std::find_if(last.changes[lane].begin(), last.changes[lane].end(),
                                           [&c](const Change& x) { return x.name == c.name; });
                    if (it == last.changes[lane].end() || sameValue(it->before, c.after)) return false;
                }
            return true;
        };
        const bool afterRelease = last.released >= 0 && nowMs() - last.released < kAfterReleaseMs && sameDrag();
        if (last.open || afterRelease) {
            mergeInto(last, edit);
            replot();
            return true;
        }
    }
    edit.open = holding;
    if (edits_.size() >= kMaxEdits) edits_.pop_front();
    edits_.push_back(std::move(edit));
    replot();
    return true;
}

void EditMarks::release()
{
    if (edits_.empty() || !edits_.back().open) return;
    edits_.back().open = false;
    edits_.back().released = nowMs();
    replot();
}

void EditMarks::clear()
{
    edits_.clear();
    replot();
}

int EditMarks::count() const
{
    return static_cast<int>(std::count_if(edits_.begin(), edits_.end(), [](const Edit& e) { return !e.open; }));
}

int EditMarks::count(int column) const
{
    return static_cast<int>(std::count_if(edits_.begin(), edits_.end(),
                                          [column](const Edit& e) { return !e.open && (e.lanes & (1u << column)); }));
}

void EditMarks::replot()
{
    ++revision_;
    // The panel replots on its frame; nothing to do here but let the next frame draw it.
    for (const auto& row : rows_)
        for (QwtPlot* p : row)
            if (p) p->canvas()->update();
}

bool EditMarks::shown(const Edit& e, int column) const
{
    if (e.open) return false;
    return overlay_ ? (column == 0 && e.lanes != 0) : (e.lanes & (1u << column)) != 0;
}

QString EditMarks::changesText(const Edit& e, int lane) const
{
    QStringList parts;
    for (const Change& c : e.changes[lane])
        parts << (c.before.isEmpty()
                      ? QStringLiteral("%1 %2").arg(c.name, c.after)
                      : QStringLiteral("%1: %2 → %3").arg(c.name, shortNumber(c.before, 6), shortNumber(c.after, 6)));
    return parts.join(QStringLiteral(", "));
}

void EditMarks::join(Cluster& c, const Edit* e, int column) const
{
    c.edits.push_back(e);
    const int lanes[2] = {overlay_ ? 0 : column, overlay_ ? 1 : column};
    QStringList mine;
    for (int lane : lanes) {
        if (!(e->lanes & (1u << lane))) continue;
        for (const Change& ch : e->changes[lane])
            if (!mine.contains(ch.name)) mine << ch.name;
    }
    c.items += static_cast<int>(mine.size());
    for (const QString& n : mine) {
        if (c.names.size() == 2) break;
        if (!c.names.contains(n)) c.names << n;
    }
}

QString EditMarks::labelOf(const Cluster& c, int column) const
{
    if (c.edits.size() == 1 && c.items == 1) {
        const int lanes[2] = {overlay_ ? 0 : column, overlay_ ? 1 : column};
        const Edit& e = *c.edits.front();
        const int lane = (e.lanes & (1u << lanes[0])) ? lanes[0] : lanes[1];
        const Change& ch = e.changes[lane].front();
        QString text = ch.before.isEmpty() ? ch.name : QStringLiteral("%1 = %2").arg(ch.name, shortNumber(ch.after, 4));
        if (overlay_ && e.lanes != 3u) text = QStringLiteral("%1: %2").arg(laneNames_[lane], text);
        return text;
    }
    // The first two names, then how many changes more ("k, eta +2"; "k +1": k twice).
    QString text = c.names.join(QStringLiteral(", "));
    if (const qsizetype more = c.items - c.names.size(); more > 0) text += QStringLiteral(" +%1").arg(more);
    return text;
}

QString EditMarks::toolTipOf(const Cluster& c, int column) const
{
    QStringList lines;
    if (c.edits.size() > 1) lines << tr("%n edits:", nullptr, static_cast<int>(c.edits.size()));
    int shown = 0;
    for (const Edit* e : c.edits) {
        if (shown == kMaxToolTipLines) {
            lines << tr("… and %n more", nullptr, static_cast<int>(c.edits.size()) - shown);
            break;
        }
        QString what;
        if (overlay_) {
            QStringList perLane;
            for (int lane = 0; lane < 2; ++lane)
                if (e->lanes & (1u << lane))
                    perLane << QStringLiteral("%1 %2").arg(laneNames_[lane], changesText(*e, lane));
            what = perLane.join(QStringLiteral("; "));
        } else {
            what = QStringLiteral("%1 %2").arg(laneNames_[column], changesText(*e, column));
        }
        lines << tr("t = %1 s: %2").arg(e->t, 0, 'f', 3).arg(what);
        ++shown;
    }
    return lines.join(QLatin1Char('\n'));
}

const std::vector<EditMarks::View>& EditMarks::drawLayout(int column, const QwtScaleMap& xMap,
                                                          const QRectF& canvas) const
{
    Cache& c = cache_[column == 1 ? 1 : 0];
    if (c.revision != revision_ || c.s1 != xMap.s1() || c.s2 != xMap.s2() || c.p1 != xMap.p1() || c.p2 != xMap.p2() ||
        c.canvas != canvas) {
        c.views = layout(column, xMap, canvas, false);
        c.revision = revision_;
        c.s1 = xMap.s1();
        c.s2 = xMap.s2();
        c.p1 = xMap.p1();
        c.p2 = xMap.p2();
        c.canvas = canvas;
    }
    return c.views;
}

std::vector<EditMarks::View> EditMarks::layout(int column, const QwtScaleMap& xMap, const QRectF& canvas,
                                               bool withToolTips) const
{
    std::vector<View> views;
    if (column < 0 || column > 1 || (overlay_ && column != 0) || canvas.width() < 4.0) return views;
    const QFontMetricsF fm(font_);
    const double h = std::ceil(fm.height()) + 2.0;
    const double left = canvas.left() + 1.0, right = canvas.right() - 1.0;
    const double maxW = std::max(8.0, right - left);

    // The marks in view, merged while the next one is closer than the last label is wide.
    std::vector<Cluster> clusters;
    std::vector<double> xs;
    for (const Edit& e : edits_) {
        if (!shown(e, column)) continue;
        const double x = xMap.transform(e.t);
        if (!std::isfinite(x) || x < canvas.left() || x > canvas.right()) continue;
        if (!clusters.empty()) {
            const double w = fm.horizontalAdvance(labelOf(clusters.back(), column)) + 2.0 * kPad;
            if (x - xs.back() < w + 2.0 * kGap) {
                join(clusters.back(), &e, column);
                continue;
            }
        }
        clusters.emplace_back();
        join(clusters.back(), &e, column);
        xs.push_back(x);
    }

    const int levels = std::clamp(static_cast<int>((canvas.height() - 4.0) / (h + kGap)), 1, kMaxLevels);
    // A label beside its line (right, else left), inside the canvas, clear of the ones placed.
    auto place = [&](const Cluster& c, double x, bool force, View& v) {
        v.t = c.edits.front()->t;
        v.x = x;
        v.edits = static_cast<int>(c.edits.size());
        if (withToolTips) v.toolTip = toolTipOf(c, column);
        v.label = labelOf(c, column);
        double w = fm.horizontalAdvance(v.label) + 2.0 * kPad;
        if (w > maxW) {
            v.label = fm.elidedText(v.label, Qt::ElideRight, maxW - 2.0 * kPad);
            w = std::min(maxW, fm.horizontalAdvance(v.label) + 2.0 * kPad);
        }
        for (int level = 0; level < levels; ++level) {
            const double y = canvas.bottom() - 2.0 - (level + 1) * h - level * kGap;
            const double candidates[3] = {x + kGap, x - kGap - w, std::clamp(x + kGap, left, right - w)};
            for (int k = 0; k < 3; ++k) {
                const double rx = candidates[k];
                if (rx < left || rx + w > right) continue;
                const QRectF r(rx, y, w, h);
                const QRectF spaced = r.adjusted(-kGap / 2, -kGap / 2, kGap / 2, kGap / 2);
                if (std::any_of(views.begin(), views.end(),
                                [&spaced](const View& o) { return o.rect.intersects(spaced); }))
                    continue;
                v.rect = r;
                return true;
            }
        }
        if (!force) return false;
        v.rect = QRectF(std::clamp(x + kGap, left, right - w), canvas.bottom() - 2.0 - h, w, h);
        return true;
    };

    std::vector<Cluster> placed;
    for (std::size_t i = 0; i < clusters.size(); ++i) {
        Cluster cur = clusters[i];
        double x = xs[i];
        for (;;) {
            View v;
            if (place(cur, x, placed.empty(), v)) {
                placed.push_back(std::move(cur));
                views.push_back(std::move(v));
                break;
            }
            // No room beside the marks before it: it joins the last one.
            Cluster prev = std::move(placed.back());
            x = views.back().x;
            placed.pop_back();
            views.pop_back();
            for (const Edit* e : cur.edits) join(prev, e, column);
            cur = std::move(prev);
        }
    }
    return views;
}

std::vector<EditMarks::View> EditMarks::views(int column) const
{
    if (rows_.empty() || column < 0 || static_cast<std::size_t>(column) >= rows_.front().size()) return {};
    const QwtPlot* p = rows_.front()[static_cast<std::size_t>(column)];
    return layout(column, p->canvasMap(QwtAxis::XBottom), p->canvas()->contentsRect());
}

bool EditMarks::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() != QEvent::ToolTip || rows_.empty()) return false;
    for (std::size_t c = 0; c < rows_.front().size() && c < 2; ++c) {
        QWidget* canvas = rows_.front()[c]->canvas();
        if (canvas != watched) continue;
        const auto* help = static_cast<QHelpEvent*>(event);
        for (const View& v : views(static_cast<int>(c))) {
            if (v.rect.contains(help->pos())) {
                QToolTip::showText(help->globalPos(), v.toolTip, canvas, v.rect.toAlignedRect());
                return true;
            }
        }
    }
    return false;
}

}  // namespace hsmc::ui
