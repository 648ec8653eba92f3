// SPDX-License-Identifier: MIT
// MetricsTable's reference run: its whole-run measures kept at a reset or a load (or on G), and
// drawn in grey under each live value by a delegate.
#include "MetricsTable.h"

#include "widgets/LaneLabels.h"
#include "widgets/Palette.h"

#include <QApplication>
#include <QPainter>
#include <QStyledItemDelegate>

#include <cmath>
#include <limits>

namespace hsmc::ui {

namespace {

// A cell with a reference value: the live value on the first line (as the item says: bold when
// better), the reference's in grey, a little smaller, on the second.
class ReferenceDelegate final : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    void paint(QPainter* painter, const QStyleOptionViewItem& option, const QModelIndex& index) const override
    {
        const QString ref = index.data(MetricsTable::kReferenceRole).toString();
        if (ref.isEmpty()) return QStyledItemDelegate::paint(painter, option, index);
        QStyleOptionViewItem o(option);
        initStyleOption(&o, index);
        const QString live = o.text;
        o.text.clear();
        const QStyle* style = o.widget ? o.widget->style() : QApplication::style();
        style->drawControl(QStyle::CE_ItemViewItem, &o, painter, o.widget);  // the background
        const QRect r = o.rect.adjusted(4, 1, -4, -1);
        const int half = r.height() / 2;
        painter->save();
        painter->setFont(o.font);
        painter->setPen(o.palette.color(QPalette::Text));
        const QRect top(r.left(), r.top(), r.width(), half);
        painter->drawText(top, Qt::AlignRight | Qt::AlignVCenter,
                          QFontMetrics(o.font).elidedText(live, Qt::ElideRight, r.width()));
        QFont small = o.font;
        small.setBold(false);
        small.setPointSizeF(small.pointSizeF() * 0.9);
        painter->setFont(small);
        painter->setPen(palette::mutedInk());
        const QRect bottom(r.left(), r.top() + half, r.width(), r.height() - half);
        painter->drawText(bottom, Qt::AlignRight | Qt::AlignVCenter,
                          QFontMetrics(small).elidedText(ref, Qt::ElideRight, r.width()));
        painter->restore();
    }

    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override
    {
        QSize s = QStyledItemDelegate::sizeHint(option, index);
        if (!index.data(MetricsTable::kReferenceRole).toString().isEmpty())
            s.setHeight(std::max(s.height(), 2 * QFontMetrics(option.font).height() + 4));
        return s;
    }
};

}  // namespace

QAbstractItemDelegate* MetricsTable::referenceDelegate(QObject* parent)
{
    return new ReferenceDelegate(parent);
}

core::Metrics MetricsTable::wholeRun(int lane) const
{
    return whole_[lane] ? whole_[lane]->result() : core::Metrics{};
}

bool MetricsTable::keepReference()
{
    bool any = false;
    for (int lane = 0; lane < 2; ++lane) any = any || (whole_[lane] && whole_[lane]->count() > 1);
    if (!any) return false;  // nothing has run: the old reference stays
    for (int lane = 0; lane < 2; ++lane) {
        reference_[lane].reset();
        if (whole_[lane] && whole_[lane]->count() > 1) {
            reference_[lane] = whole_[lane]->result();
            referenceEnd_[lane] = lastT_[lane];
        }
    }
    dirty_ = true;
    refresh();
    return true;
}

void MetricsTable::clearReference()
{
    if (!hasReference()) return;
    reference_[0].reset();
    reference_[1].reset();
    showReference();
}

void MetricsTable::showReference()
{
    if (!plant_) return;
    const int n = plant_->subsystems();
    auto text = [](double v, int prec, const QString& notFinite) {
        return std::isfinite(v) ? QString::number(v, 'f', prec) : notFinite;
    };
    const QString dash = QStringLiteral("—");
    for (int lane = 0; lane < 2; ++lane) {
        QStringList values;
        if (const std::optional<core::Metrics>& m = reference_[lane]) {
            const double rms =
                m->duration > 0.0 ? std::sqrt(m->integralU2 / m->duration) : std::numeric_limits<double>::quiet_NaN();
            values << text(m->settlingTimeAll(), 3, tr("not settled")) << text(m->peakAbsU, 3, dash)
                   << text(m->chatteringIndex, 1, dash) << text(rms, 4, dash);
            for (int i = 0; i < n; ++i) values << text(m->iae[2 * i], 4, dash);
        }
        for (int r = 0; r < rowCount(); ++r) {
            QTableWidgetItem* it = item(r, lane);
            if (!it) continue;
            const QVariant want = r < values.size() ? QVariant(tr("ref %1").arg(values[r])) : QVariant();
            if (it->data(kReferenceRole) != want) it->setData(kReferenceRole, want);
        }
    }
    updateHeaders();
}

}  // namespace hsmc::ui
