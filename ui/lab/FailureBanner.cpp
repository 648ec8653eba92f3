// SPDX-License-Identifier: MIT
#include "FailureBanner.h"

#include "PlotPanel.h"

#include <QFontMetrics>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

#include <qwt_plot.h>

#include <algorithm>

namespace hsmc::ui {

FailureBanner::FailureBanner(PlotPanel* plots)
    // Colour and a symbol (⚠), for colour-blind viewers.
    : PlotOverlayBar(plots, QStringLiteral("failureBanner"), {"#fde7ea", "#b00020", "#5f0010"}), plots_(plots)
{
    // The text over the whole width, the buttons in a row under it.
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(8, 6, 6, 6);
    label_ = new QLabel(this);
    label_->setObjectName(QStringLiteral("failureText"));
    label_->setWordWrap(true);
    label_->setTextFormat(Qt::PlainText);
    v->addWidget(label_);
    auto* h = new QHBoxLayout;
    h->addStretch(1);
    restore_ = new QPushButton(tr("Restore the last settings that stayed upright"), this);
    restore_->setObjectName(QStringLiteral("restoreUpright"));
    h->addWidget(restore_);
    auto* close = new QToolButton(this);
    close->setText(QStringLiteral("✕"));
    close->setToolTip(tr("Hide this banner (the parameters stay as they are)"));
    close->setAutoRaise(true);
    h->addWidget(close);
    v->addLayout(h);
    connect(restore_, &QPushButton::clicked, this, [this] { emit restoreRequested(lane_); });
    connect(close, &QToolButton::clicked, this, &QWidget::hide);
}

void FailureBanner::showFailure(int lane, const QString& message, const QStringList& causes, bool canRestore)
{
    lane_ = lane;
    QString text = QStringLiteral("⚠ ") + message + QLatin1Char('.');
    if (causes.isEmpty())
        text += QLatin1Char('\n') + tr("No cause shows in the parameters: the initial state or the disturbance may be "
                                       "more than these gains can hold.");
    else
        text += QLatin1Char('\n') + tr("Likely cause: %1.").arg(causes.join(QStringLiteral("; ")));
    text += QLatin1Char('\n') + tr("Reset (R) starts again from the initial state with these same parameters.");
    label_->setText(text);
    restore_->setEnabled(canRestore);
    restore_->setToolTip(canRestore ? tr("Apply the last parameters under which the run stayed within its envelope "
                                         "for 2 s (undoable), and start again from the initial state")
                                    : tr("No settings of this run stayed upright for 2 s yet"));
    place();
    show();
    raise();
}

QString FailureBanner::text() const
{
    return label_->text();
}

void FailureBanner::place()
{
    // Across the top of the lane's column: the union of its plots, in the panel's coordinates.
    const QList<DashboardCell> cells = plots_->dashboardCells();
    const bool overlay = std::none_of(cells.begin(), cells.end(), [](const DashboardCell& c) { return c.column > 0; });
    QRect column;
    for (const DashboardCell& c : cells)
        if (overlay || c.column == lane_) column |= QRect(c.plot->mapTo(plots_, QPoint(0, 0)), c.plot->size());
    if (column.isEmpty()) column = plots_->rect();
    const int w = std::max(220, column.width() - 16);
    // The button says it in full where it fits, and shorter in a narrow column (never cut off).
    const QString full = tr("Restore the last settings that stayed upright");
    const QFontMetrics fm(restore_->font());
    const int room = w - 60;  // the margins and the ✕ beside it
    restore_->setText(fm.horizontalAdvance(full) + 24 <= room ? full : tr("Restore upright settings"));
    placeIn(column, Qt::AlignTop);
}

}  // namespace hsmc::ui
