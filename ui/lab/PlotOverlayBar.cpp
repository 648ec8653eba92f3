// SPDX-License-Identifier: MIT
#include "PlotOverlayBar.h"

#include <QEvent>
#include <QLayout>

#include <algorithm>

namespace hsmc::ui {

PlotOverlayBar::PlotOverlayBar(QWidget* over, const QString& objectName, Colours colours) : QFrame(over), over_(over)
{
    setObjectName(objectName);
    setAutoFillBackground(true);
    setFrameShape(QFrame::StyledPanel);
    setStyleSheet(QStringLiteral("#%1 { background: %2; border: 2px solid %3; border-radius: 4px; }"
                                 "#%1 QLabel { color: %4; }")
                      .arg(objectName, QLatin1String(colours.background), QLatin1String(colours.border),
                           QLatin1String(colours.text)));
    over_->installEventFilter(this);
    hide();
}

bool PlotOverlayBar::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == over_ && (event->type() == QEvent::Resize || event->type() == QEvent::LayoutRequest) && isVisible())
        place();
    return QFrame::eventFilter(watched, event);
}

void PlotOverlayBar::placeIn(const QRect& area, Qt::Alignment edge, int minWidth)
{
    const int w = std::max(minWidth, area.width() - 16);
    setFixedWidth(w);
    const int h = layout() && layout()->hasHeightForWidth() ? layout()->totalHeightForWidth(w) : sizeHint().height();
    const int x = area.left() + (area.width() - w) / 2;
    setGeometry(x, edge & Qt::AlignBottom ? area.bottom() - h - 8 : area.top() + 8, w, h);
}

}  // namespace hsmc::ui
