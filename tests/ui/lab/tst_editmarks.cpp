// SPDX-License-Identifier: MIT
// The edit marks on the plots (offscreen): one mark per edit, only in the columns of the lanes the
// edit changed, a slider drag marked once at its release; marks closer than a label merge into
// one that lists them all, and merge again when the zoom changes; no label overlaps another or
// leaves its canvas. First on a PlotPanel fed with a real trace (the edits as the simulation
// reports them), then in the real lab window with its simulation thread and controls.
#include "EditHistory.h"
#include "EditLanes.h"
#include "EditMarks.h"
#include "LabDriving.h"
#include "LabTuning.h"
#include "LabWindow.h"
#include "MetricsTable.h"
#include "ParameterPanel.h"
#include "ParameterSlider.h"
#include "PlotPanel.h"

#include "sim/Scenario.h"
#include "sim/Simulator.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFontMetricsF>
#include <QHelpEvent>
#include <QSlider>
#include <QToolTip>
#include <QtTest>

#include <qwt_interval.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_scale_map.h>

using namespace hsmc;
using hsmc::test::applied;
using hsmc::test::typeInto;
using hsmc::ui::EditMarks;
using hsmc::ui::LabWindow;
using hsmc::ui::PlotPanel;

namespace {

core::Event edit(std::uint32_t lanes, std::vector<core::Assignment> changes)
{
    core::Event e;
    e.kind = core::EventKind::Edit;
    e.lanes = lanes;
    e.changes = std::move(changes);
    return e;
}

// Every label of a column inside its canvas and clear of every other, each rectangle at least as
// large as its text in the labels' font.
void checkLabels(const PlotPanel& panel, int column)
{
    const QRect canvas = panel.plot(0, column)->canvas()->contentsRect();
    const QFontMetricsF fm(panel.marks().labelFont());
    const auto views = panel.markViews(column);
    for (std::size_t i = 0; i < views.size(); ++i) {
        const QRectF& r = views[i].rect;
        QVERIFY2(r.width() + 1e-6 >= fm.horizontalAdvance(views[i].label) && r.height() + 1e-6 >= fm.height(),
                 qPrintable(views[i].label));
        QVERIFY2(r.left() >= canvas.left() && r.right() <= canvas.right() + 1 && r.top() >= canvas.top() &&
                     r.bottom() <= canvas.bottom() + 1,
                 qPrintable(QStringLiteral("'%1' at %2,%3 %4×%5 leaves the canvas %6×%7")
                                .arg(views[i].label)
                                .arg(r.left())
                                .arg(r.top())
                                .arg(r.width())
                                .arg(r.height())
                                .arg(canvas.width())
                                .arg(canvas.height())));
        for (std::size_t j = i + 1; j < views.size(); ++j)
            QVERIFY2(!r.intersects(views[j].rect),
                     qPrintable(QStringLiteral("'%1' overlaps '%2'").arg(views[i].label, views[j].label)));
    }
}

}  // namespace

class TestEditMarks : public QObject {
    Q_OBJECT

    // `seconds` of the paper's Pendubot, both lanes.
    static void feed(PlotPanel& panel, double seconds)
    {
        const core::Scenario s = core::Scenario::paper("pendubot");
        core::Simulator sim = core::makeSimulator(s);
        sim.run(seconds, [&](std::uint64_t, std::span<const core::Sample> rows) {
            panel.append(0, rows[0]);
            panel.append(1, rows[1]);
        });
    }
    static std::unique_ptr<PlotPanel> makePanel(int width = 1000)
    {
        auto panel = std::make_unique<PlotPanel>();
        panel->setPlant(core::makePlant("pendubot"), 1e-3);
        panel->setEditBaseline(core::Scenario::paper("pendubot"));
        panel->resize(width, 700);
        panel->show();
        if (!QTest::qWaitForWindowExposed(panel.get())) return nullptr;
        feed(*panel, 5.0);
        return panel;
    }

    static std::unique_ptr<LabWindow> makeWindow()
    {
        auto w = std::make_unique<LabWindow>(core::Scenario::paper("pendubot"));
        w->prompts().warn = [](const QString&, const QString& text) { QWARN(qPrintable(text)); };
        w->resize(1366, 768);
        w->show();
        if (!QTest::qWaitForWindowExposed(w.get())) return nullptr;
        return w;
    }

private slots:
    void whichLanesAnEditChanges()
    {
        // HRFSMC's switching gain is the fuzzy eta(S_n): it does not read the constant eta; HRSMC
        // does not read the fuzzy block (the method page, eq. 17).
        const core::Scenario s = core::Scenario::paper("pendubot");
        QCOMPARE(ui::changedLanes(edit(3, {{"eta", "2"}}), s), 1u);
        QCOMPARE(ui::changedLanes(edit(3, {{"k1", "2"}}), s), 2u);
        QCOMPARE(ui::changedLanes(edit(3, {{"p3", "0.2"}, {"y7", "1"}}), s), 2u);
        QCOMPARE(ui::changedLanes(edit(3, {{"k", "4"}}), s), 3u);
        QCOMPARE(ui::changedLanes(edit(1, {{"k1", "4"}}), s), 0u);  // HRSMC's k1: nothing runs differently
        QCOMPARE(ui::changedLanes(edit(0, {{"amplitude", "0.05"}}), s), 3u);
        QCOMPARE(ui::parameterSymbol(QStringLiteral("lambda2")), QStringLiteral("λ₂"));
        QCOMPARE(ui::parameterSymbol(QStringLiteral("dbar1")), QStringLiteral("d\u0304₁"));
        QCOMPARE(ui::parameterSymbol(QStringLiteral("c3")), QStringLiteral("c₃"));
        QCOMPARE(ui::parameterSymbol(QStringLiteral("mismatch")), QStringLiteral("mismatch"));
        // The baselines' names, as their sliders write them.
        QCOMPARE(ui::parameterSymbol(QStringLiteral("lqr_q2")), QStringLiteral("q₂"));
        QCOMPARE(ui::parameterSymbol(QStringLiteral("lqr_r")), QStringLiteral("R"));
        QCOMPARE(ui::parameterSymbol(QStringLiteral("smc_a3")), QStringLiteral("a₃"));
        QCOMPARE(ui::parameterSymbol(QStringLiteral("smc_phi")), QStringLiteral("φ"));
        QCOMPARE(ui::parameterSymbol(QStringLiteral("st_k2")), QStringLiteral("k₂"));
        QCOMPARE(ui::parameterSymbol(QStringLiteral("c4")), QStringLiteral("c₄"));
        // The real plant's settings (mask 0): both lanes, named as the tab names them.
        QCOMPARE(ui::changedLanes(edit(0, {{"err.theta2", "0.1"}}), s), 3u);
        QCOMPARE(ui::parameterSymbol(QStringLiteral("err.theta2")), QStringLiteral("Δθ₂"));
        QCOMPARE(ui::parameterSymbol(QStringLiteral("err.M")), QStringLiteral("ΔM"));
        QCOMPARE(ui::parameterSymbol(QStringLiteral("fric.c3")), QStringLiteral("F₃"));
        QCOMPARE(ui::parameterSymbol(QStringLiteral("lag")), QStringLiteral("τ"));
    }

    void twoEditsTenMillisecondsApartAreOneMark()
    {
        auto panel = makePanel();
        QVERIFY(panel);
        // Both lanes: k (read by both controllers), then 10 ms later eta (HRSMC's constant gain;
        // HRFSMC's switching gain is its fuzzy eta(S_n), which does not read it).
        panel->addEdit(2.0, edit(3, {{"k", "4"}}));
        panel->addEdit(2.01, edit(3, {{"eta", "2"}}));
        QVERIFY(panel->refresh());
        QCOMPARE(panel->markCount(0), 2);
        QCOMPARE(panel->markCount(1), 1);  // eta does not change HRFSMC
        const auto left = panel->markViews(0);
        QCOMPARE(left.size(), std::size_t{1});
        QCOMPARE(left[0].edits, 2);
        QCOMPARE(left[0].label, QStringLiteral("k, η"));
        // The tooltip lists both, with their times and old → new values (the paper's k = 3.687,
        // eta = 1.5; conventions page).
        QVERIFY2(left[0].toolTip.contains(QStringLiteral("t = 2.000 s: HRSMC k: 3.687 → 4")),
                 qPrintable(left[0].toolTip));
        QVERIFY2(left[0].toolTip.contains(QStringLiteral("t = 2.010 s: HRSMC η: ")), qPrintable(left[0].toolTip));
        QVERIFY(left[0].toolTip.contains(QStringLiteral("→ 2")));
        // Hovering the label shows that tooltip; elsewhere on the canvas, the plot's own.
        QWidget* canvas = panel->plot(0, 0)->canvas();
        const QPoint at = left[0].rect.center().toPoint();
        QHelpEvent hover(QEvent::ToolTip, at, canvas->mapToGlobal(at));
        QApplication::sendEvent(canvas, &hover);
        QTRY_COMPARE(QToolTip::text(), left[0].toolTip);
        QToolTip::hideText();
        const QPoint away(canvas->width() / 2, 10);
        QHelpEvent elsewhere(QEvent::ToolTip, away, canvas->mapToGlobal(away));
        QApplication::sendEvent(canvas, &elsewhere);
        QTRY_VERIFY(QToolTip::text().startsWith(QStringLiteral("Drag: zoom")));
        QToolTip::hideText();
        const auto right = panel->markViews(1);
        QCOMPARE(right.size(), std::size_t{1});
        QCOMPARE(right[0].label, QStringLiteral("k = 4"));
        QVERIFY(!right[0].toolTip.contains(QStringLiteral("η")));
        QVERIFY(!right[0].toolTip.contains(QStringLiteral("HRSMC ")));

        // Zoomed in on the two (40 ms over 800 px: 10 ms is 200 px, wider than a label): two marks.
        QwtScaleMap zoom;
        zoom.setScaleInterval(1.99, 2.03);
        zoom.setPaintInterval(0, 800);
        const auto apart = panel->marks().layout(0, zoom, QRectF(0, 0, 800, 150));
        QCOMPARE(apart.size(), std::size_t{2});
        QCOMPARE(apart[0].label, QStringLiteral("k = 4"));
        QCOMPARE(apart[1].label, QStringLiteral("η = 2"));
        // The whole run on a narrow canvas: one again.
        QwtScaleMap whole;
        whole.setScaleInterval(0.0, 5.0);
        whole.setPaintInterval(0, 300);
        QCOMPARE(panel->marks().layout(0, whole, QRectF(0, 0, 300, 150)).size(), std::size_t{1});
    }

    void mergedLabelsNameTheFirstThenCount()
    {
        auto panel = makePanel();
        QVERIFY(panel);
        panel->addEdit(2.0, edit(1, {{"k", "4"}}));
        panel->addEdit(2.002, edit(1, {{"eta", "2"}}));
        panel->addEdit(2.004, edit(1, {{"c1", "6"}}));
        panel->addEdit(2.006, edit(1, {{"lambda1", "1.5"}}));
        panel->refresh();
        const auto v = panel->markViews(0);
        QCOMPARE(v.size(), std::size_t{1});
        QCOMPARE(v[0].label, QStringLiteral("k, η +2"));
        QCOMPARE(v[0].toolTip.count(QLatin1Char('\n')), 4);    // "4 edits:" and one line each
        QCOMPARE(panel->markViews(1).size(), std::size_t{0});  // HRSMC only: nothing on HRFSMC
        // The same parameter twice (a typed value, then its undo): one name, one change more.
        panel->addEdit(3.0, edit(2, {{"k", "5"}}));
        panel->addEdit(3.003, edit(2, {{"k", "3.687"}}));
        panel->refresh();
        const auto twice = panel->markViews(1);
        QCOMPARE(twice.size(), std::size_t{1});
        QCOMPARE(twice[0].label, QStringLiteral("k +1"));
        QVERIFY(twice[0].toolTip.contains(QStringLiteral("k: 3.687 → 5")));
        QVERIFY(twice[0].toolTip.contains(QStringLiteral("k: 5 → 3.687")));
    }

    void aHeldControlGathersItsEditsIntoOneMark()
    {
        auto panel = makePanel();
        QVERIFY(panel);
        bool held = true;
        panel->setEditHeld([&held] { return held; });
        // A drag of k on both lanes: the simulation applies each value as it comes.
        panel->addEdit(2.0, edit(3, {{"k", "4"}}));
        panel->addEdit(2.1, edit(3, {{"k", "5"}}));
        panel->addEdit(2.2, edit(3, {{"k", "6"}}));
        QCOMPARE(panel->markCount(), 0);  // not over yet: nothing drawn
        panel->refresh();
        QCOMPARE(panel->markViews(0).size(), std::size_t{0});
        held = false;
        panel->releaseEdits();
        QCOMPARE(panel->markCount(0), 1);
        QCOMPARE(panel->markCount(1), 1);
        // The drag's last value, reported after the release, is still the drag.
        panel->addEdit(2.25, edit(3, {{"k", "6.5"}}));
        QCOMPARE(panel->markCount(0), 1);
        panel->refresh();
        auto v = panel->markViews(0);
        QCOMPARE(v.size(), std::size_t{1});
        QCOMPARE(v[0].t, 2.25);  // marked where the last value took effect
        QCOMPARE(v[0].label, QStringLiteral("k = 6.5"));
        QCOMPARE(v[0].toolTip, QStringLiteral("t = 2.250 s: HRSMC k: 3.687 → 6.5"));
        // An undo right after, back to where the drag started: an edit of its own.
        panel->addEdit(2.3, edit(3, {{"k", "3.687"}}));
        QCOMPARE(panel->markCount(0), 2);
        QCOMPARE(panel->markCount(1), 2);
        // So is another parameter.
        panel->addEdit(2.35, edit(3, {{"c1", "6"}}));
        QCOMPARE(panel->markCount(0), 3);
    }

    void labelsStayApartAndInsideTheCanvas_data()
    {
        QTest::addColumn<int>("width");
        QTest::addColumn<double>("window");
        QTest::newRow("1000 px, 10 s") << 1000 << 10.0;
        QTest::newRow("1000 px, whole run") << 1000 << 0.0;
        QTest::newRow("520 px, 10 s") << 520 << 10.0;
        QTest::newRow("1600 px, 2 s") << 1600 << 2.0;
    }
    void labelsStayApartAndInsideTheCanvas()
    {
        QFETCH(int, width);
        QFETCH(double, window);
        auto panel = makePanel(width);
        QVERIFY(panel);
        panel->setWindow(window);
        // Edits every 70 … 400 ms on both lanes, one lane, the fuzzy block, and one at the very
        // last sample (its label must go left of its line, not off the canvas).
        const char* names[] = {"k", "eta", "c1", "lambda1", "k1", "dbar1", "p3", "c2"};
        double t = 0.2;
        int i = 0;
        while (t < 4.99) {
            const std::uint32_t lanes = i % 3 == 0 ? 3 : (i % 3 == 1 ? 1 : 2);
            panel->addEdit(t, edit(lanes, {{names[i % 8], QString::number(1.0 + i * 0.37).toStdString()}}));
            t += 0.07 + 0.33 * ((i * 7) % 5) / 4.0;
            ++i;
        }
        panel->addEdit(5.0, edit(3, {{"k", "9.75"}}));
        panel->refresh();
        for (int column = 0; column < 2; ++column) {
            checkLabels(*panel, column);
            const auto views = panel->markViews(column);
            QVERIFY(!views.empty());
            const QwtPlot* p = panel->plot(0, column);
            // Every edit in view is in one mark: none lost in a merge.
            const QwtInterval x = p->axisInterval(QwtAxis::XBottom);
            int inView = 0, counted = 0;
            double s = 0.2;
            for (int k = 0; k < i; ++k) {
                const std::uint32_t lanes = k % 3 == 0 ? 3 : (k % 3 == 1 ? 1 : 2);
                const bool reads = column == 0 ? std::string(names[k % 8]) != "k1" && std::string(names[k % 8]) != "p3"
                                               : std::string(names[k % 8]) != "eta";
                if ((lanes & (1u << column)) && reads && s >= x.minValue() && s <= x.maxValue()) ++inView;
                s += 0.07 + 0.33 * ((k * 7) % 5) / 4.0;
            }
            ++inView;  // the one at t = 5
            for (const auto& v : views) counted += v.edits;
            QCOMPARE(counted, inView);
        }
        // Narrower: the marks merge again, still apart and inside.
        panel->resize(width / 2, 700);
        QTest::qWait(20);
        panel->refresh();
        for (int column = 0; column < 2; ++column) checkLabels(*panel, column);
    }

    void aMarkAtTheRightEdgeIsLabelledOnItsLeft()
    {
        auto panel = makePanel();
        QVERIFY(panel);
        panel->setWindow(2.0);  // t = 3 … 5 s: the last sample at the canvas' right edge
        panel->addEdit(5.0, edit(3, {{"k", "9.75"}}));
        panel->refresh();
        for (int column = 0; column < 2; ++column) {
            const auto views = panel->markViews(column);
            QCOMPARE(views.size(), std::size_t{1});
            const double x = panel->plot(0, column)->canvasMap(QwtAxis::XBottom).transform(5.0);
            QCOMPARE(views[0].x, x);
            QVERIFY(views[0].rect.right() <= x);
            checkLabels(*panel, column);
        }
    }

    void aDragIsOneMarkAtItsReleaseOnBothColumns()
    {
        auto w = makeWindow();
        QVERIFY(w);
        w->run();
        QTRY_VERIFY(w->bridge()->status().simTime > 0.2);
        ui::ParameterSlider* k = w->parameters()->control(QStringLiteral("k"));
        QCOMPARE(k->value(), 3.687);  // the paper's k; "Both controllers" is the default target
        QSlider* s = k->slider();
        s->setSliderDown(true);
        for (int pos : {s->value() + 20, s->value() + 60, s->value() + 120, s->value() + 170}) {
            s->setSliderPosition(pos);
            QTest::qWait(40);
        }
        // The values were applied live, but no mark yet: the drag is not over.
        QTRY_VERIFY(applied(*w, 0, "k") > 3.687 + 1.0);
        QCOMPARE(w->plots()->markCount(), 0);
        s->setSliderDown(false);
        const double dragged = k->value();
        QTRY_COMPARE(applied(*w, 0, "k"), dragged);
        QTRY_COMPARE(w->plots()->markCount(0), 1);
        QTRY_COMPARE(w->plots()->markCount(1), 1);
        QTest::qWait(300);  // the drag's late reports do not add marks
        QCOMPARE(w->plots()->markCount(0), 1);
        QCOMPARE(w->plots()->markCount(1), 1);
        QTRY_VERIFY(w->plots()->refresh() || true);
        for (int column = 0; column < 2; ++column) {
            const auto views = w->plots()->markViews(column);
            QCOMPARE(views.size(), std::size_t{1});
            QCOMPARE(views[0].label, QStringLiteral("k = %1").arg(dragged, 0, 'g', 4));
            QVERIFY2(views[0].toolTip.contains(QStringLiteral("k: 3.687 → ")), qPrintable(views[0].toolTip));
            QVERIFY(views[0].toolTip.startsWith(QStringLiteral("t = ")));
            QVERIFY(views[0].toolTip.contains(column == 0 ? QStringLiteral("HRSMC") : QStringLiteral("HRFSMC")));
            QVERIFY(!views[0].label.contains(QStringLiteral("HRFSMC")) &&
                    !views[0].label.contains(QStringLiteral("HRSMC")));
        }
        // The live metrics of both lanes start at the drag's edits.
        QVERIFY2(w->metrics()->spanText(0).contains(QStringLiteral("last edit: k")),
                 qPrintable(w->metrics()->spanText(0)));
        QVERIFY(w->metrics()->spanText(1).contains(QStringLiteral("last edit: k")));

        // Undo is an edit too: one more mark on each column.
        w->tuning()->history()->undo->trigger();
        QTRY_COMPARE(applied(*w, 0, "k"), 3.687);
        QTRY_COMPARE(w->plots()->markCount(0), 2);
        QTRY_COMPARE(w->plots()->markCount(1), 2);
    }

    void anHrsmcOnlyEditIsNotMarkedOnHrfsmc()
    {
        auto w = makeWindow();
        QVERIFY(w);
        w->run();
        auto* target = w->parameters()->findChild<QComboBox*>(QStringLiteral("targetBox"));
        QVERIFY(target);
        target->setCurrentIndex(1);  // HRSMC only
        typeInto(w->parameters()->control(QStringLiteral("k"))->spinBox(), QStringLiteral("4.25"));
        QTRY_COMPARE(applied(*w, 0, "k"), 4.25);
        QTRY_COMPARE(w->plots()->markCount(0), 1);
        QTest::qWait(200);
        QCOMPARE(w->plots()->markCount(1), 0);
        QCOMPARE(applied(*w, 1, "k"), 3.687);
        QCOMPARE(w->metrics()->spanText(1), QStringLiteral("since reset"));
        QVERIFY(w->metrics()->spanText(0).contains(QStringLiteral("last edit: k")));
    }

    void aK1EditIsMarkedOnHrfsmcOnly()
    {
        auto w = makeWindow();
        QVERIFY(w);
        w->run();
        // "Both controllers": k1 goes to both lanes' parameters, but only HRFSMC reads it.
        typeInto(w->parameters()->control(QStringLiteral("k1"))->spinBox(), QStringLiteral("2.5"));
        QTRY_COMPARE(applied(*w, 1, "k1"), 2.5);
        QTRY_COMPARE(w->plots()->markCount(1), 1);
        QTest::qWait(200);
        QCOMPARE(w->plots()->markCount(0), 0);
        w->plots()->refresh();
        const auto views = w->plots()->markViews(1);
        QCOMPARE(views.size(), std::size_t{1});
        QCOMPARE(views[0].label, QStringLiteral("k₁ = 2.5"));
        QVERIFY(views[0].toolTip.contains(QStringLiteral("HRFSMC k₁: 0.01 → 2.5")));
        QCOMPARE(w->metrics()->spanText(0), QStringLiteral("since reset"));
        QVERIFY(w->metrics()->spanText(1).contains(QStringLiteral("last edit: k₁")));
        // A reset starts both spans and drops the marks.
        w->action(QStringLiteral("actionReset"))->trigger();
        QTRY_COMPARE(w->plots()->markCount(), 0);
        QCOMPARE(w->metrics()->spanText(1), QStringLiteral("since reset"));
    }

    // Not a check: with HSMC_SCREENSHOT=file.png, a picture of the lab at 1366×768 after several
    // edits (a drag, an HRSMC-only gain, k1, two quick edits, an undo), for people to look at.
    void screenshot()
    {
        const QString path = qEnvironmentVariable("HSMC_SCREENSHOT");
        if (path.isEmpty()) QSKIP("HSMC_SCREENSHOT is not set");
        auto w = makeWindow();
        QVERIFY(w);
        w->setRate(2.0);
        w->run();
        auto wait = [&](double t) { QTRY_VERIFY_WITH_TIMEOUT(w->bridge()->status().simTime > t, 20000); };
        wait(1.5);
        ui::ParameterSlider* k = w->parameters()->control(QStringLiteral("k"));
        QSlider* s = k->slider();
        s->setSliderDown(true);
        for (int step = 1; step <= 6; ++step) {
            s->setSliderPosition(s->value() + 25);
            QTest::qWait(30);
        }
        s->setSliderDown(false);
        wait(3.0);
        auto* target = w->parameters()->findChild<QComboBox*>(QStringLiteral("targetBox"));
        target->setCurrentIndex(1);
        typeInto(w->parameters()->control(QStringLiteral("eta"))->spinBox(), QStringLiteral("2.5"));
        target->setCurrentIndex(0);
        wait(4.5);
        typeInto(w->parameters()->control(QStringLiteral("k1"))->spinBox(), QStringLiteral("3"));
        typeInto(w->parameters()->control(QStringLiteral("c1"))->spinBox(), QStringLiteral("6.5"));
        typeInto(w->parameters()->control(QStringLiteral("lambda1"))->spinBox(), QStringLiteral("1.2"));
        wait(6.5);
        w->tuning()->history()->undo->trigger();
        wait(9.5);
        w->pause();
        QTest::qWait(400);
        w->plots()->refresh();
        QVERIFY(w->grab().save(path));
    }
};

QTEST_MAIN(TestEditMarks)
#include "tst_editmarks.moc"
