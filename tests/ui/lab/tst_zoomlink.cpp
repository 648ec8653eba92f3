// SPDX-License-Identifier: MIT
// ZoomLink: the plots follow the run (the last N seconds, or the whole run) until a plot shows a
// range the panel did not set — a zoom or pan — which then holds for every time axis and for that
// row's y-axis, until resume().
#include "ZoomLink.h"

#include <QtTest>

using hsmc::ui::ZoomLink;

class TestZoomLink : public QObject {
    Q_OBJECT
private slots:
    void followsTheRun_data()
    {
        QTest::addColumn<double>("tLast");
        QTest::addColumn<double>("window");
        QTest::addColumn<double>("x0");
        QTest::addColumn<double>("x1");
        QTest::newRow("10 s window at t = 25") << 25.0 << 10.0 << 15.0 << 25.0;
        QTest::newRow("10 s window at t = 3: [0, 10]") << 3.0 << 10.0 << 0.0 << 10.0;
        QTest::newRow("whole run at t = 42") << 42.0 << 0.0 << 0.0 << 42.0;
        QTest::newRow("whole run at t = 0.2: at least 1 s") << 0.2 << 0.0 << 0.0 << 1.0;
    }
    void followsTheRun()
    {
        QFETCH(double, tLast);
        QFETCH(double, window);
        QFETCH(double, x0);
        QFETCH(double, x1);
        ZoomLink z;
        z.setRows(3);
        QVERIFY(z.following());
        const auto [a, b] = z.xRange(tLast, window);
        QCOMPARE(a, x0);
        QCOMPARE(b, x1);
    }

    void aZoomInOnePlotHoldsEveryTimeAxisAndItsRow()
    {
        ZoomLink z;
        z.setRows(3);
        // Before the panel set anything, what a plot shows is not a user's zoom.
        QVERIFY(!z.observe(0, 2.0, 3.0, -1.0, 1.0));
        z.setX(15.0, 25.0);
        for (int r = 0; r < 3; ++r) z.setY(r, -1.0, 1.0);
        QVERIFY(z.armed());
        // What the panel set, give or take rounding, is no zoom.
        QVERIFY(!z.observe(1, 15.0, 25.0 * (1.0 + 1e-13), -1.0, 1.0));
        QVERIFY(z.following());
        // Row 1 zoomed in: time and that row's y held, the other rows' y still automatic.
        QVERIFY(z.observe(1, 18.0, 19.0, -0.2, 0.3));
        QVERIFY(!z.following());
        const auto [x0, x1] = z.xRange(40.0, 10.0);
        QCOMPARE(x0, 18.0);
        QCOMPARE(x1, 19.0);
        QVERIFY(z.userY(1));
        QVERIFY(!z.userY(0));
        QVERIFY(!z.userY(2));
        QCOMPARE(z.yRange(1).first, -0.2);
        QCOMPARE(z.yRange(1).second, 0.3);
        QCOMPARE(z.yRange(0).first, -1.0);
        // Resume: follow again.
        z.resume();
        QVERIFY(z.following());
        QVERIFY(!z.userY(1));
        QCOMPARE(z.xRange(40.0, 10.0).first, 30.0);
    }

    void newRowsFollowTheRun()
    {
        ZoomLink z;
        z.setRows(2);
        z.setX(0.0, 10.0);
        z.setY(0, -1.0, 1.0);
        z.setY(1, -1.0, 1.0);
        QVERIFY(z.observe(0, 1.0, 2.0, -1.0, 1.0));
        z.setRows(5);  // a new plant
        QVERIFY(z.following());
        QVERIFY(!z.armed());
        QCOMPARE(z.rows(), 5);
    }
};

QTEST_APPLESS_MAIN(TestZoomLink)
#include "tst_zoomlink.moc"
