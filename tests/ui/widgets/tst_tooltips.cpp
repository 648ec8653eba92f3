// SPDX-License-Identifier: MIT
// ToolTips on the offscreen platform: a long plain-text tooltip, of a widget or of an item view's
// item, is shown wrapped and inside the screen, even when asked for at the screen's right edge;
// a short one and rich text are left to Qt as they are.
#include "ToolTips.h"

#include <QApplication>
#include <QHelpEvent>
#include <QLabel>
#include <QScreen>
#include <QTableWidget>
#include <QTextDocument>
#include <QToolTip>
#include <QtTest>

using hsmc::ui::ToolTips;

namespace {
// The long definition of a metric, as the lab's tables carry (about 250 characters on one line).
const QString kLong = QStringLiteral(
    "Settling time: the first time after which every angle of the plant stays within 2 % of the largest "
    "deviation from upright seen since the last edit or reset, measured from that instant, in seconds; "
    "not settled when it never does");

QWidget* shownTip()
{
    for (QWidget* w : QApplication::topLevelWidgets())
        if (w->isVisible() && QByteArray(w->metaObject()->className()) == "QTipLabel") return w;
    return nullptr;
}
}  // namespace

class TestToolTips : public QObject {
    Q_OBJECT

    void askAt(QWidget* w, const QPoint& local)
    {
        QHelpEvent e(QEvent::ToolTip, local, w->mapToGlobal(local));
        QApplication::sendEvent(w, &e);
    }
    QRect screen() const { return QGuiApplication::primaryScreen()->geometry(); }

private slots:
    void initTestCase() { ToolTips::install(); }
    void cleanup() { QToolTip::hideText(); }

    void wrappingKeepsTheWordsAndBreaks()
    {
        QCOMPARE(ToolTips::wrapped(QStringLiteral("k: reaching gain")), QStringLiteral("k: reaching gain"));
        QCOMPARE(ToolTips::wrapped(QStringLiteral("<b>rich</b>")), QStringLiteral("<b>rich</b>"));
        const QString w = ToolTips::wrapped(kLong + QStringLiteral("\n<a & b>"));
        QVERIFY(Qt::mightBeRichText(w));
        QVERIFY(w.contains(QStringLiteral("&lt;a &amp; b&gt;")));
        QVERIFY(w.contains(QStringLiteral("<br>")));
    }

    void aLongTooltipAtTheRightEdgeStaysOnTheScreen()
    {
        // Without wrapping the one line is wider than the offscreen screen itself.
        QVERIFY(QFontMetrics(QToolTip::font()).horizontalAdvance(kLong) > screen().width());
        QLabel label(QStringLiteral("settling"));
        label.setToolTip(kLong);
        label.move(screen().right() - 60, 100);
        label.show();
        QVERIFY(QTest::qWaitForWindowExposed(&label));
        askAt(&label, QPoint(5, 5));
        QWidget* tip = nullptr;
        QTRY_VERIFY((tip = shownTip()) != nullptr);
        QVERIFY2(
            screen().contains(tip->geometry()),
            qPrintable(
                QStringLiteral("tip %1,%2 %3x%4").arg(tip->x()).arg(tip->y()).arg(tip->width()).arg(tip->height())));
    }

    void anItemsLongTooltipStaysOnTheScreen()
    {
        QTableWidget table(1, 1);
        auto* item = new QTableWidgetItem(QStringLiteral("0.61 s"));
        item->setToolTip(kLong);
        table.setItem(0, 0, item);
        table.move(screen().right() - 200, 100);
        table.show();
        QVERIFY(QTest::qWaitForWindowExposed(&table));
        const QRect cell = table.visualItemRect(item);
        askAt(table.viewport(), cell.center());
        QWidget* tip = nullptr;
        QTRY_VERIFY((tip = shownTip()) != nullptr);
        QVERIFY(screen().contains(tip->geometry()));
    }
};

QTEST_MAIN(TestToolTips)
#include "tst_tooltips.moc"
