// SPDX-License-Identifier: MIT
// ui/study/StudyMapPlot: which cell a point of the canvas is in (cells span to the midpoints of
// their neighbours; geometric midpoints on a log axis — worked by hand below), the range of the
// shown values for a lane and for the difference lane 1 − lane 0, and a click reporting only
// cells that have a result; a cell painted exactly within its bounds, and the raster's pixel hint
// (one cell, on linear axes only) that lets the spectrogram look values up once per cell.
#include "study/StudyMapPlot.h"
#include "study/StudyRaster.h"

#include "sim/Scenario.h"

#include <qwt_plot_canvas.h>
#include <qwt_plot_item.h>

#include <QSignalSpy>
#include <QtTest>

using hsmc::core::CellResult;
using hsmc::core::StudyMetric;
using hsmc::ui::StudyMapPlot;

namespace {

// c1 ∈ {5, 5.5, 6} × k ∈ {2, 4}: cell = iy·3 + ix.
hsmc::core::StudySpec grid()
{
    hsmc::core::StudySpec s;
    s.base = hsmc::core::Scenario::paper("pendubot");
    s.axes = {{"c1", 5.0, 6.0, 3, hsmc::core::Spacing::Linear}, {"k", 2.0, 4.0, 2, hsmc::core::Spacing::Linear}};
    return s;
}

CellResult cell(std::size_t index, double settling0, double settling1)
{
    CellResult c;
    c.index = index;
    c.lanes.resize(2);
    c.lanes[0].settlingTime = settling0;
    c.lanes[1].settlingTime = settling1;
    return c;
}

QPoint canvasPoint(const StudyMapPlot& plot, double x, double y)
{
    return QPointF(plot.transform(QwtAxis::XBottom, x), plot.transform(QwtAxis::YLeft, y)).toPoint();
}

}  // namespace

class TestStudyMapPlot : public QObject {
    Q_OBJECT
private slots:
    void cellUnderAPoint_data();
    void cellUnderAPoint();
    void logAxisCellsMeetAtGeometricMidpoints();
    void rangeOfALaneAndOfTheDifference();
    void clickReportsComputedCellsOnly();
    void aCellIsPaintedWithinItsBounds();
    void pixelHintIsOneCellOnLinearAxesOnly();
};

void TestStudyMapPlot::cellUnderAPoint_data()
{
    QTest::addColumn<double>("c1");
    QTest::addColumn<double>("k");
    QTest::addColumn<int>("expected");  // -1: outside
    // x edges 4.75 | 5.25 | 5.75 | 6.25; y edges 1 | 3 | 5.
    QTest::newRow("first cell") << 5.0 << 2.0 << 0;
    QTest::newRow("left of the first midpoint") << 5.2 << 2.5 << 0;
    QTest::newRow("right of the first midpoint") << 5.3 << 2.5 << 1;
    QTest::newRow("last column, second row") << 6.2 << 3.5 << 5;
    QTest::newRow("lower edge region") << 5.5 << 1.2 << 1;
    QTest::newRow("right of the grid") << 6.4 << 2.0 << -1;
    QTest::newRow("above the grid") << 5.5 << 5.4 << -1;
}

void TestStudyMapPlot::cellUnderAPoint()
{
    QFETCH(double, c1);
    QFETCH(double, k);
    QFETCH(int, expected);
    StudyMapPlot plot;
    plot.resize(640, 480);
    plot.setStudy(grid(), 0, StudyMetric::SettlingTime);
    plot.setAxisScale(QwtAxis::XBottom, 4.5, 6.5);  // room outside the grid
    plot.setAxisScale(QwtAxis::YLeft, 0.5, 5.5);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.replot();
    const auto got = plot.cellAt(canvasPoint(plot, c1, k));
    if (expected < 0) {
        QVERIFY(!got);
    } else {
        QVERIFY(got);
        QCOMPARE(*got, static_cast<std::size_t>(expected));
    }
}

void TestStudyMapPlot::logAxisCellsMeetAtGeometricMidpoints()
{
    hsmc::core::StudySpec s;
    s.base = hsmc::core::Scenario::paper("pendubot");
    // 0.01, 0.1, 1: cells meet at sqrt(0.001) ≈ 0.0316 and sqrt(0.1) ≈ 0.316 (a linear axis would
    // put the first edge at 0.055).
    s.axes = {{"amplitude", 0.01, 1.0, 3, hsmc::core::Spacing::Log}};
    StudyMapPlot plot;
    plot.resize(640, 300);
    plot.setStudy(s, 0, StudyMetric::Iae);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.replot();
    QCOMPARE(plot.cellAt(canvasPoint(plot, 0.025, 0.5)).value_or(99), std::size_t{0});
    QCOMPARE(plot.cellAt(canvasPoint(plot, 0.04, 0.5)).value_or(99), std::size_t{1});
    QCOMPARE(plot.cellAt(canvasPoint(plot, 0.3, 0.5)).value_or(99), std::size_t{1});
    QCOMPARE(plot.cellAt(canvasPoint(plot, 0.33, 0.5)).value_or(99), std::size_t{2});
}

void TestStudyMapPlot::rangeOfALaneAndOfTheDifference()
{
    StudyMapPlot lane0, diff;
    lane0.setStudy(grid(), 0, StudyMetric::SettlingTime);
    diff.setStudy(grid(), -1, StudyMetric::SettlingTime);
    const std::vector<CellResult> cells{cell(0, 2.0, 1.0), cell(5, 1.0, 1.5), cell(3, NAN, 0.7)};
    lane0.addResults(cells);
    diff.addResults(cells);
    // Lane 0: 2.0 and 1.0 (the NaN of cell 3 is "never settled", not a value).
    QCOMPARE(lane0.dataRange(), (std::pair{1.0, 2.0}));
    // Lane 1 − lane 0: 1.0 − 2.0 = −1, 1.5 − 1.0 = 0.5.
    QCOMPARE(diff.dataRange(), (std::pair{-1.0, 0.5}));
    lane0.clearResults();
    QCOMPARE(lane0.dataRange(), (std::pair{0.0, 1.0}));  // nothing yet: the documented default
}

void TestStudyMapPlot::clickReportsComputedCellsOnly()
{
    StudyMapPlot plot;
    plot.resize(640, 480);
    plot.setStudy(grid(), 1, StudyMetric::SettlingTime);
    plot.addResult(cell(4, 1.0, 1.2));
    plot.refreshNow();
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.replot();
    QSignalSpy clicked(&plot, &StudyMapPlot::cellClicked);
    QTest::mouseClick(plot.canvas(), Qt::LeftButton, {}, canvasPoint(plot, 5.0, 2.0));  // cell 0: no result
    QCOMPARE(clicked.count(), 0);
    QTest::mouseClick(plot.canvas(), Qt::LeftButton, {}, canvasPoint(plot, 5.5, 4.0));  // cell 4
    QCOMPARE(clicked.count(), 1);
    QCOMPARE(clicked.at(0).at(0).value<std::size_t>(), std::size_t{4});
}

void TestStudyMapPlot::aCellIsPaintedWithinItsBounds()
{
    StudyMapPlot plot;
    plot.resize(640, 480);
    plot.setStudy(grid(), 0, StudyMetric::SettlingTime);
    plot.setAxisScale(QwtAxis::XBottom, 4.5, 6.5);
    plot.setAxisScale(QwtAxis::YLeft, 0.5, 5.5);
    // The paper's mark and the c1 guide would cover some of the points looked at.
    for (QwtPlotItem* item : plot.itemList(QwtPlotItem::Rtti_PlotMarker)) item->setVisible(false);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.addResult(cell(4, 1.0, 1.2));  // only the middle cell of the top row: c1 ∈ [5.25, 5.75] × k ∈ [3, 5]
    plot.refreshNow();
    const QImage image = plot.canvas()->grab().toImage();
    const auto colourAt = [&](double c1, double k) { return image.pixel(canvasPoint(plot, c1, k)); };
    const QRgb inside = colourAt(5.5, 4.0);
    QVERIFY(inside != colourAt(5.5, 2.0));  // the empty cell below is not painted
    // A few pixels inside each edge: the cell's colour; a few outside: not.
    for (const auto& [c1, k] : {std::pair{5.29, 4.0}, {5.71, 4.0}, {5.5, 3.1}, {5.5, 4.9}, {5.29, 3.1}, {5.71, 4.9}})
        QVERIFY2(colourAt(c1, k) == inside, qPrintable(QStringLiteral("c1 %1, k %2").arg(c1).arg(k)));
    for (const auto& [c1, k] : {std::pair{5.21, 4.0}, {5.79, 4.0}, {5.5, 2.9}, {5.5, 5.1}})
        QVERIFY2(colourAt(c1, k) != inside, qPrintable(QStringLiteral("c1 %1, k %2").arg(c1).arg(k)));
}

void TestStudyMapPlot::pixelHintIsOneCellOnLinearAxesOnly()
{
    hsmc::ui::StudyRaster raster;
    // x 5, 5.5, 6: edges 4.75 … 6.25, cells 0.5 wide; y 2, 4: edges 1 … 5, cells 2 high.
    raster.setAxes({5.0, 5.5, 6.0}, {2.0, 4.0}, false, false);
    QCOMPARE(raster.pixelHint({}), QRectF(4.75, 1.0, 0.5, 2.0));
    // A 1-D grid is one row on y ∈ [0, 1].
    raster.setAxes({5.0, 5.5, 6.0}, {}, false, false);
    QCOMPARE(raster.pixelHint({}), QRectF(4.75, 0.0, 0.5, 1.0));
    // Log cells differ in width: no hint, values looked up per screen pixel.
    raster.setAxes({0.01, 0.1, 1.0}, {2.0, 4.0}, true, false);
    QVERIFY(raster.pixelHint({}).isNull());
    raster.setAxes({5.0, 5.5, 6.0}, {0.01, 0.1}, false, true);
    QVERIFY(raster.pixelHint({}).isNull());
}
QTEST_MAIN(TestStudyMapPlot)
#include "tst_studymapplot.moc"
