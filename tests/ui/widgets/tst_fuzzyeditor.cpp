// SPDX-License-Identifier: MIT
// FuzzyEditor: dragging a peak handle on the membership plot changes params() and the switching
// curve (checked against core::FuzzyGain::eta for the new peaks and against hand-worked values),
// peaks never pass a neighbour, editing an output centre changes the curve, and setParams and
// setLiveSurface emit nothing.
#include "FuzzyEditor.h"
#include "control/FuzzyGain.h"
#include "control/SlidingModeController.h"

#include <qwt_plot.h>
#include <qwt_scale_map.h>

#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QtTest>
#include "Near.h"

#include <cmath>

using hsmc::core::FuzzyGain;
using hsmc::core::FuzzyParams;
using hsmc::ui::FuzzyEditor;

Q_DECLARE_METATYPE(hsmc::core::FuzzyParams)

namespace {
// The drawn curve is piecewise linear with its kinks sampled, so interpolating it is exact.
double curveAt(const QPolygonF& c, double S)
{
    for (qsizetype i = 1; i < c.size(); ++i)
        if (c[i - 1].x() <= S && S <= c[i].x()) {
            const double w = (S - c[i - 1].x()) / (c[i].x() - c[i - 1].x());
            return c[i - 1].y() + w * (c[i].y() - c[i - 1].y());
        }
    return std::nan("");
}

bool ordered(const FuzzyParams& f)
{
    for (int j = 1; j < hsmc::core::kFuzzySets; ++j)
        if (!(f.peaks[j] > f.peaks[j - 1])) return false;
    return true;
}

// Every drawn sample equals eta(S)·sgn(S) from the core for the editor's current parameters.
void verifyCurveMatchesCore(const FuzzyEditor& e)
{
    const QPolygonF c = e.switchingSamples();
    QVERIFY(c.size() > 100);
    for (const QPointF& pt : c) {
        const double want = FuzzyGain::eta(e.params(), e.sScale(), pt.x()) * hsmc::core::sgn(pt.x());
        HSMC_COMPARE_NEAR(pt.y(), want, 1e-12, QStringLiteral("S = %1").arg(pt.x()));
    }
}
}  // namespace

class TestFuzzyEditor : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void defaultCurveIsK1Sat();
    void setParamsEmitsNothing();
    void dragPeakChangesParamsAndCurve();
    void dragPastNeighbourStopsShort_data();
    void dragPastNeighbourStopsShort();
    void shoulderDragStopsAtPlotEdge();
    void pressAwayFromHandleDoesNothing();
    void editCentreChangesCurve();
    void sScaleStretchesCurve();
    void liveSurfaceMarker();

private:
    QPoint handle(int j) const { return editor->peakHandlePosition(j).toPoint(); }
    QPoint zPixel(double z) const
    {
        const QwtScaleMap xm = editor->membershipPlot()->canvasMap(QwtPlot::xBottom);
        return {qRound(xm.transform(z)), handle(0).y()};
    }
    QWidget* canvas() const { return editor->membershipPlot()->canvas(); }
    // A real drag: press on the handle, several moves, release.
    void drag(int j, double toZ, bool release = true)
    {
        const QPoint from = handle(j), to = zPixel(toZ);
        QTest::mousePress(canvas(), Qt::LeftButton, {}, from);
        for (int k = 1; k <= 8; ++k) QTest::mouseMove(canvas(), from + (to - from) * k / 8);
        if (release) QTest::mouseRelease(canvas(), Qt::LeftButton, {}, to);
    }

    FuzzyEditor* editor = nullptr;
};

void TestFuzzyEditor::init()
{
    qRegisterMetaType<FuzzyParams>();
    editor = new FuzzyEditor;
    editor->resize(1000, 420);
    editor->show();
    QVERIFY(QTest::qWaitForWindowExposed(editor));
}

void TestFuzzyEditor::cleanup()
{
    delete editor;
    editor = nullptr;
}

void TestFuzzyEditor::defaultCurveIsK1Sat()
{
    // SPEC §3: with the default sets the fuzzy term equals k1·sat(S_n / S_scale).
    const QPolygonF c = editor->switchingSamples();
    for (double S : {-1.25, -1.0, -0.5, -0.1, 0.2, 0.6667, 1.0, 1.2})
        HSMC_COMPARE_NEAR(curveAt(c, S), 0.01 * hsmc::core::sat(S), 1e-4);
    verifyCurveMatchesCore(*editor);
}

void TestFuzzyEditor::setParamsEmitsNothing()
{
    QSignalSpy spy(editor, &FuzzyEditor::paramsEdited);
    FuzzyParams f;
    f.peaks = {-1.2, -0.8, -0.3, 0.05, 0.2, 0.9, 1.1};
    f.centres = {2, 1, 0.5, 0.1, 0.4, 0.8, 1.5};
    f.k1 = 3.0;
    editor->setParams(f, 0.5);
    QCOMPARE(spy.count(), 0);
    QCOMPARE(editor->params().peaks, f.peaks);
    QCOMPARE(editor->params().centres, f.centres);
    QCOMPARE(editor->centreSpinBox(0)->value(), 2.0);
    verifyCurveMatchesCore(*editor);
}

void TestFuzzyEditor::dragPeakChangesParamsAndCurve()
{
    QSignalSpy spy(editor, &FuzzyEditor::paramsEdited);
    QSignalSpy finished(editor, &FuzzyEditor::dragFinished);
    const QPolygonF before = editor->switchingSamples();
    drag(1, -0.5, false);  // peak B from -0.667 to about -0.5, still held
    QVERIFY(editor->isDragging());
    QCOMPARE(finished.count(), 0);
    QTest::mouseRelease(canvas(), Qt::LeftButton, {}, zPixel(-0.5));
    QVERIFY(!editor->isDragging());
    QCOMPARE(finished.count(), 1);  // once, at the release

    const FuzzyParams f = editor->params();
    HSMC_COMPARE_NEAR(f.peaks[1], -(0.5), 0.01, QString::number(f.peaks[1]));
    QVERIFY(spy.count() >= 1);  // emitted as the drag proceeds
    QCOMPARE(spy.last().at(0).value<FuzzyParams>().peaks, f.peaks);
    for (const auto& args : spy) QVERIFY(ordered(args.at(0).value<FuzzyParams>()));
    // The others did not move.
    const FuzzyParams d;
    for (int j : {0, 2, 3, 4, 5, 6}) QCOMPARE(f.peaks[j], d.peaks[j]);

    verifyCurveMatchesCore(*editor);
    // Hand-worked: at S = -0.75 (z between A = -1 and B = p), mu_A = (p - z)/(p + 1),
    // mu_B = (z + 1)/(p + 1); eta = 0.01·(mu_A·1 + mu_B·0.667). With p = -0.5 exactly:
    // mu = (0.5, 0.5), eta = 0.008335, and the term is -0.008335 (sgn(S) = -1).
    const double p = f.peaks[1], z = -0.75;
    const double muA = (p - z) / (p + 1.0), muB = (z + 1.0) / (p + 1.0);
    const QPolygonF after = editor->switchingSamples();
    HSMC_COMPARE_NEAR(curveAt(after, z), -(0.01 * (muA + 0.667 * muB)), 1e-12);
    HSMC_COMPARE_NEAR(curveAt(after, z), -(0.008335), 1e-4);
    // Before the drag the same point was on the straight line: -0.0075.
    HSMC_COMPARE_NEAR(curveAt(before, z), -(0.0075), 1e-6);
}

void TestFuzzyEditor::dragPastNeighbourStopsShort_data()
{
    QTest::addColumn<int>("set");
    QTest::addColumn<double>("target");
    QTest::addColumn<int>("neighbour");
    QTest::newRow("C right past D and E") << 2 << 0.5 << 3;
    QTest::newRow("E left past D and C") << 4 << -0.6 << 3;
    QTest::newRow("F right past G") << 5 << 1.25 << 6;
    QTest::newRow("B left past A") << 1 << -1.25 << 0;
}

void TestFuzzyEditor::dragPastNeighbourStopsShort()
{
    QFETCH(int, set);
    QFETCH(double, target);
    QFETCH(int, neighbour);
    QSignalSpy spy(editor, &FuzzyEditor::paramsEdited);
    drag(set, target, false);
    const FuzzyParams f = editor->params();
    const double gap = neighbour > set ? f.peaks[neighbour] - f.peaks[set] : f.peaks[set] - f.peaks[neighbour];
    HSMC_COMPARE_NEAR(gap, FuzzyEditor::kMinPeakGap, 1e-9, QString::number(gap));
    QCOMPARE(f.peaks[neighbour], FuzzyParams{}.peaks[neighbour]);  // the neighbour is not pushed
    QVERIFY(ordered(f));
    QVERIFY(editor->isPeakBlocked());  // shown: the handle turns red and the hint says why
    QVERIFY(editor->hintText().contains(QStringLiteral("stops")));
    for (const auto& args : spy) QVERIFY(ordered(args.at(0).value<FuzzyParams>()));
    QTest::mouseRelease(canvas(), Qt::LeftButton, {}, zPixel(target));
    QVERIFY(!editor->isPeakBlocked());
    verifyCurveMatchesCore(*editor);
}

void TestFuzzyEditor::shoulderDragStopsAtPlotEdge()
{
    drag(0, -5.0);  // far outside the plot
    QVERIFY(editor->params().peaks[0] >= -1.3 - 1e-9);
    drag(0, -5.0);  // again: the range must not creep outwards
    QVERIFY(editor->params().peaks[0] >= -1.3 - 1e-9);
    verifyCurveMatchesCore(*editor);
}

void TestFuzzyEditor::pressAwayFromHandleDoesNothing()
{
    QSignalSpy spy(editor, &FuzzyEditor::paramsEdited);
    QSignalSpy finished(editor, &FuzzyEditor::dragFinished);
    const QPoint empty = zPixel(-0.5) + QPoint(0, 120);  // mid-plot, between handles and far below
    QTest::mousePress(canvas(), Qt::LeftButton, {}, empty);
    QTest::mouseMove(canvas(), empty + QPoint(60, 0));
    QTest::mouseRelease(canvas(), Qt::LeftButton, {}, empty + QPoint(60, 0));
    QCOMPARE(spy.count(), 0);
    QCOMPARE(finished.count(), 0);  // no drag, no end of one
    QCOMPARE(editor->params().peaks, FuzzyParams{}.peaks);
}

void TestFuzzyEditor::editCentreChangesCurve()
{
    QSignalSpy spy(editor, &FuzzyEditor::paramsEdited);
    QDoubleSpinBox* d = editor->centreSpinBox(3);  // rule D: eta(0) = k1·y_D
    d->setFocus();
    d->selectAll();
    QTest::keyClicks(d, QStringLiteral("0.5"));
    QTest::keyClick(d, Qt::Key_Enter);
    QCOMPARE(editor->params().centres[3], 0.5);
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.last().at(0).value<FuzzyParams>().centres[3], 0.5);
    verifyCurveMatchesCore(*editor);
    // Hand-worked: at S = 0.1, z lies between D (0) and E (0.333): w = 0.1/0.333,
    // eta = 0.01·((1 - w)·0.5 + w·0.333) = 0.004499; and sgn makes the curve jump at S = 0.
    const QPolygonF c = editor->switchingSamples();
    const double w = 0.1 / 0.333;
    HSMC_COMPARE_NEAR(curveAt(c, 0.1), 0.01 * ((1 - w) * 0.5 + w * 0.333), 1e-9);
    HSMC_COMPARE_NEAR(curveAt(c, -0.1), -(0.01 * ((1 - w) * 0.5 + w * 0.333)), 1e-9);
    HSMC_COMPARE_NEAR(curveAt(c, 1e-6), 0.005, 1e-5);

    QTest::keyClick(d, Qt::Key_Up);  // one step of 0.05
    QCOMPARE(spy.count(), 2);
    HSMC_COMPARE_NEAR(editor->params().centres[3], 0.55, 1e-12);
    verifyCurveMatchesCore(*editor);
}

void TestFuzzyEditor::sScaleStretchesCurve()
{
    editor->setParams(FuzzyParams{}, 0.001);  // the paper-like early saturation (SPEC §7)
    const QPolygonF c = editor->switchingSamples();
    HSMC_COMPARE_NEAR(curveAt(c, 0.0005), 0.005, 1e-6);  // k1·sat(0.5)
    HSMC_COMPARE_NEAR(curveAt(c, 0.0012), 0.01, 1e-9);   // saturated
    verifyCurveMatchesCore(*editor);
}

void TestFuzzyEditor::liveSurfaceMarker()
{
    QSignalSpy spy(editor, &FuzzyEditor::paramsEdited);
    editor->setLiveSurface(0.42);
    QCOMPARE(editor->liveSurface(), 0.42);
    // The marker is drawn on the curve at (S_n, eta(S_n)·sgn(S_n)), in HRFSMC orange. The
    // pixels probed are 3 px right and down of its centre: inside the disc, off the 45° curve.
    QwtPlot* plot = editor->switchingPlot();
    const QPoint at =
        QPoint(qRound(plot->canvasMap(QwtPlot::xBottom).transform(0.42)),
               qRound(plot->canvasMap(QwtPlot::yLeft).transform(FuzzyGain::eta(FuzzyParams{}, 1.0, 0.42)))) +
        QPoint(3, 3);
    QTRY_VERIFY(plot->canvas()->grab().toImage().pixelColor(at) == QColor(0xff, 0x7f, 0x0e));
    const QPoint moved =
        QPoint(qRound(plot->canvasMap(QwtPlot::xBottom).transform(-0.9)),
               qRound(plot->canvasMap(QwtPlot::yLeft).transform(-FuzzyGain::eta(FuzzyParams{}, 1.0, -0.9)))) +
        QPoint(3, 3);
    QVERIFY(plot->canvas()->grab().toImage().pixelColor(moved) != QColor(0xff, 0x7f, 0x0e));  // not yet
    editor->setLiveSurface(-0.9);
    QTRY_VERIFY(plot->canvas()->grab().toImage().pixelColor(moved) == QColor(0xff, 0x7f, 0x0e));
    editor->setLiveSurface(25.0);  // far outside: kept, drawn at the edge
    QCOMPARE(editor->liveSurface(), 25.0);
    QCOMPARE(spy.count(), 0);
}

QTEST_MAIN(TestFuzzyEditor)
#include "tst_fuzzyeditor.moc"
