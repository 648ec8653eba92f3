// SPDX-License-Identifier: MIT
// The plot grid's layout in the real lab window on the offscreen platform (issue 12): after a
// plant round trip (Ctrl+2, then Ctrl+1) and after a resize, the two columns (HRSMC | HRFSMC)
// are equally wide, the rows fill the panel (no blank band under the last one), and one time
// instant is the same x pixel in every row of a column, so the edit marks line up.
#include "LabWindow.h"
#include "PlotPanel.h"

#include <QtTest>

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_scale_map.h>

using namespace hsmc;
using hsmc::ui::LabWindow;
using hsmc::ui::PlotPanel;

namespace {
constexpr int kTolPx = 1;  // one pixel of rounding
constexpr int kGapPx = 6;  // the grid's bottom margin (2 px) and a little
}  // namespace

class TestPlotLayout : public QObject {
    Q_OBJECT

    // What is wrong with the grid, empty when nothing is.
    static QString problems(const PlotPanel& panel)
    {
        QStringList out;
        const int rows = panel.rowCount();
        if (rows == 0) return QStringLiteral("no rows");
        int lowest = 0;
        for (int c = 0; c < 2; ++c) {
            // The pixels (in the panel) of the time axis' two ends, in the first row.
            const QwtPlot* top = panel.plot(0, c);
            for (int r = 0; r < rows; ++r) {
                const QwtPlot* p = panel.plot(r, c);
                if (!p->isVisible()) {
                    out << QStringLiteral("r%1c%2 hidden").arg(r).arg(c);
                    continue;
                }
                lowest = std::max(lowest, p->geometry().bottom());
                for (const bool end : {false, true}) {
                    auto px = [&panel, end](const QwtPlot* q) {
                        const QwtScaleMap m = q->canvasMap(QwtAxis::XBottom);
                        const double x = end ? m.s2() : m.s1();
                        return q->canvas()->mapTo(&panel, QPointF(m.transform(x), 0.0)).x();
                    };
                    if (std::abs(px(p) - px(top)) > kTolPx)
                        out << QStringLiteral("r%1c%2 time axis %3 at %4 px, row 0 at %5 px")
                                   .arg(r)
                                   .arg(c)
                                   .arg(end ? QStringLiteral("end") : QStringLiteral("start"))
                                   .arg(px(p))
                                   .arg(px(top));
                }
            }
        }
        for (int r = 0; r < rows; ++r) {
            const int w0 = panel.plot(r, 0)->width(), w1 = panel.plot(r, 1)->width();
            if (std::abs(w0 - w1) > kTolPx) out << QStringLiteral("row %1 columns %2 | %3 px").arg(r).arg(w0).arg(w1);
            const int c0 = panel.plot(r, 0)->canvas()->width(), c1 = panel.plot(r, 1)->canvas()->width();
            if (std::abs(c0 - c1) > kTolPx) out << QStringLiteral("row %1 canvases %2 | %3 px").arg(r).arg(c0).arg(c1);
        }
        const int gap = panel.height() - 1 - lowest;
        if (gap > kGapPx) out << QStringLiteral("%1 px blank under the last row").arg(gap);
        return out.join(QStringLiteral("; "));
    }

    // The grid settles within a few frames (layout, a refresh that aligns, the layout again).
#define HSMC_VERIFY_GRID(w, where)                              \
    QTRY_VERIFY2_WITH_TIMEOUT(problems(*(w).plots()).isEmpty(), \
                              qPrintable(QStringLiteral("%1: %2").arg(where, problems(*(w).plots()))), 3000)

private slots:
    void afterAPlantRoundTrip_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::newRow("1366x768") << QSize(1366, 768);
        QTest::newRow("1920x1080") << QSize(1920, 1080);
    }
    void afterAPlantRoundTrip()
    {
        QFETCH(QSize, size);
        LabWindow w(core::Scenario::paper("pendubot"));
        w.resize(size);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.plots()->rowCount(), 4);
        HSMC_VERIFY_GRID(w, QStringLiteral("at start"));

        QTest::keyClick(&w, Qt::Key_2, Qt::ControlModifier);  // the cart: five rows
        QTRY_COMPARE(w.plots()->rowCount(), 5);
        HSMC_VERIFY_GRID(w, QStringLiteral("the cart"));

        QTest::keyClick(&w, Qt::Key_1, Qt::ControlModifier);  // back to the Pendubot's four
        QTRY_COMPARE(w.plots()->rowCount(), 4);
        HSMC_VERIFY_GRID(w, QStringLiteral("back to the Pendubot"));

        // A run: the tick labels change width as the values grow; still aligned.
        QTest::keyClick(&w, Qt::Key_Space);
        QTRY_VERIFY_WITH_TIMEOUT(w.plots()->curvePoints(0, 0) > 300, 10000);
        QTest::keyClick(&w, Qt::Key_Space);
        HSMC_VERIFY_GRID(w, QStringLiteral("after a run"));
    }

    void afterAResize()
    {
        LabWindow w(core::Scenario::paper("cart-double-pendulum"));
        w.resize(1920, 1080);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        HSMC_VERIFY_GRID(w, QStringLiteral("1920x1080"));
        for (const QSize s : {QSize(1366, 768), QSize(1024, 768), QSize(1600, 900)}) {
            w.resize(s);
            HSMC_VERIFY_GRID(w, QStringLiteral("%1x%2").arg(s.width()).arg(s.height()));
        }
    }
};

QTEST_MAIN(TestPlotLayout)
#include "tst_plotlayout.moc"
