// SPDX-License-Identifier: MIT
#include "ToolTips.h"

#include <QAbstractItemView>
#include <QApplication>
#include <QHelpEvent>
#include <QTextDocument>
#include <QToolTip>
#include <QWidget>

namespace hsmc::ui {

namespace {
// Longer than this on one line and a tooltip is wrapped (about a third of a 1024 px screen).
constexpr qsizetype kLongLine = 60;

bool hasLongLine(const QString& text)
{
    qsizetype run = 0;
    for (const QChar c : text) {
        run = c == QLatin1Char('\n') ? 0 : run + 1;
        if (run > kLongLine) return true;
    }
    return false;
}
}  // namespace

void ToolTips::install()
{
    auto* app = qApp;
    if (!app || app->findChild<ToolTips*>(QString(), Qt::FindDirectChildrenOnly)) return;
    app->installEventFilter(new ToolTips(app));
}

QString ToolTips::wrapped(const QString& text)
{
    if (text.isEmpty() || Qt::mightBeRichText(text) || !hasLongLine(text)) return text;
    QString html = text.toHtmlEscaped();
    html.replace(QLatin1Char('\n'), QStringLiteral("<br>"));
    return QStringLiteral("<p>") + html + QStringLiteral("</p>");
}

bool ToolTips::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() != QEvent::ToolTip || !watched->isWidgetType()) return false;
    auto* widget = static_cast<QWidget*>(watched);
    auto* help = static_cast<QHelpEvent*>(event);
    QString text = widget->toolTip();
    if (text.isEmpty()) {
        // An item view's item: the view's viewport gets the event.
        auto* view = qobject_cast<QAbstractItemView*>(widget->parentWidget());
        if (!view || view->viewport() != widget) return false;
        const QModelIndex index = view->indexAt(help->pos());
        if (!index.isValid()) return false;
        text = index.data(Qt::ToolTipRole).toString();
    }
    const QString wrappedText = wrapped(text);
    if (wrappedText == text) return false;  // Qt shows it as it is
    QToolTip::showText(help->globalPos(), wrappedText, widget);
    return true;
}

}  // namespace hsmc::ui
