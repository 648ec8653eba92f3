// SPDX-License-Identifier: MIT
// LabWindow end to end on the offscreen platform: the real window, the real simulation thread,
// driven through its real controls (keys, sliders, spin boxes, the fuzzy editor's signal).
#include "DataCursor.h"
#include "LabWindow.h"
#include "MetricsTable.h"
#include "ParameterPanel.h"
#include "ParameterSlider.h"
#include "PlotPanel.h"

#include "batch/RunAndMeasure.h"
#include "io/CsvWriter.h"
#include "io/Preset.h"
#include "io/TraceExport.h"
#include "plants/Plant.h"
#include "widgets/FuzzyEditor.h"
#include "widgets/PlantView.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMessageBox>
#include <QPointer>
#include <QProgressDialog>
#include <QPushButton>
#include <QSlider>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>
#include "Near.h"

#include <cmath>
#include <sstream>
#include <string>

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>

using namespace hsmc;
using hsmc::ui::LabWindow;

class TestLabWindow : public QObject {
    Q_OBJECT

    static void waitForSamples(LabWindow& w, std::size_t n)
    {
        QTRY_VERIFY_WITH_TIMEOUT(w.plots()->curvePoints(0, 0) >= n && w.plots()->curvePoints(0, 1) >= n, 15000);
    }
    static void show(LabWindow& w)
    {
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
    }

private slots:
    void opensWithThePendubotRows()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        QCOMPARE(w.plots()->positionRows(), 2);  // x1, x3
        QCOMPARE(w.plots()->rowCount(), 4);      // + u + surfaces
        QVERIFY(w.plots()->plot(0, 0)->isVisible());
        QVERIFY(w.plots()->plot(0, 1)->isVisible());
        QCOMPARE(w.plots()->curvePoints(0, 0), std::size_t{0});
        QVERIFY(w.parameters()->control(QStringLiteral("c1")));
        QVERIFY(!w.parameters()->control(QStringLiteral("c3")));  // n = 2
        // Every action that does something has a shortcut, shown in its menu.
        for (const char* name :
             {"actionRun", "actionStep", "actionReset", "actionOverlay", "actionResetZoom", "actionPresentation",
              "actionDuration", "actionFaster", "actionSlower", "actionFuzzyEditor"}) {
            QAction* a = w.action(QString::fromLatin1(name));
            QVERIFY2(a, name);
            QVERIFY2(!a->shortcut().isEmpty(), name);
        }
        QCOMPARE(w.action(QStringLiteral("actionRun"))->shortcut(), QKeySequence(Qt::Key_Space));
    }

    void spaceRunsAndPausesAndCurvesFill()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        QTest::keyClick(&w, Qt::Key_Space);
        QVERIFY(w.action(QStringLiteral("actionRun"))->isChecked());
        waitForSamples(w, 200);
        // Every row of both columns is fed, the surfaces row with s1, s2 and S_n.
        for (int r = 0; r < w.plots()->rowCount(); ++r) {
            QVERIFY(w.plots()->curvePoints(r, 0) > 0);
            QVERIFY(w.plots()->curvePoints(r, 1) > 0);
        }
        QCOMPARE(w.plots()->plot(3, 0)->itemList(QwtPlotItem::Rtti_PlotCurve).size(), 3);
        // The metrics table is fed from the same samples.
        QTRY_VERIFY(w.metrics()->count(0) > 100 && w.metrics()->count(1) > 100);
        QVERIFY(w.metrics()->metrics(0).peakAbsU > 0.0);
        QTest::keyClick(&w, Qt::Key_Space);
        QVERIFY(!w.action(QStringLiteral("actionRun"))->isChecked());
        QTRY_VERIFY(!w.bridge()->status().running);
    }

    void sliderAndSpinBoxReachTheSimulation()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        w.run();
        waitForSamples(w, 10);
        ui::ParameterSlider* k = w.parameters()->control(QStringLiteral("k"));
        QVERIFY(k);
        const double before = w.bridge()->appliedParams(0).k;

        // The slider: keyboard page-up on the real QSlider.
        QSignalSpy applied(w.bridge(), &ui::SimulationBridge::paramsApplied);
        k->slider()->setFocus();
        QTest::keyClick(k->slider(), Qt::Key_PageUp);
        const double fromSlider = k->spinBox()->value();
        QVERIFY(fromSlider > before);
        QTRY_COMPARE_WITH_TIMEOUT(w.bridge()->appliedParams(0).k, fromSlider, 5000);
        QTRY_COMPARE_WITH_TIMEOUT(w.bridge()->appliedParams(1).k, fromSlider, 5000);  // Both by default
        QVERIFY(applied.count() > 0);
        QTRY_VERIFY(w.plots()->markCount() > 0);  // a mark on the time axis

        // The spin box: type a value and press Enter.
        QDoubleSpinBox* spin = k->spinBox();
        spin->setFocus();
        spin->selectAll();
        QTest::keyClicks(spin, QStringLiteral("4.25"));
        QTest::keyClick(spin, Qt::Key_Enter);
        QCOMPARE(spin->value(), 4.25);
        QTRY_COMPARE_WITH_TIMEOUT(w.bridge()->appliedParams(0).k, 4.25, 5000);
        QTRY_COMPARE_WITH_TIMEOUT(w.bridge()->appliedParams(1).k, 4.25, 5000);
        QCOMPARE(k->slider()->value(), static_cast<int>(std::lround(4.25 / 20.0 * 1000)));

        // Only HRFSMC: choose the target, then edit k1.
        auto* target = w.findChild<QComboBox*>(QStringLiteral("targetBox"));
        QVERIFY(target);
        target->setCurrentIndex(2);
        ui::ParameterSlider* k1 = w.parameters()->control(QStringLiteral("k1"));
        k1->spinBox()->setFocus();
        k1->spinBox()->selectAll();
        QTest::keyClicks(k1->spinBox(), QStringLiteral("2.5"));
        QTest::keyClick(k1->spinBox(), Qt::Key_Enter);
        QTRY_COMPARE_WITH_TIMEOUT(w.bridge()->appliedParams(1).fuzzy.k1, 2.5, 5000);
        QVERIFY(w.bridge()->appliedParams(0).fuzzy.k1 != 2.5);
        QCOMPARE(w.fuzzyEditor()->params().k1, 2.5);  // the editor's curve follows
    }

    void thePanelShowsWhatTheSimulationHolds()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        w.run();
        waitForSamples(w, 10);
        ui::ParameterPanel* panel = w.parameters();
        ui::ParameterSlider* k = panel->control(QStringLiteral("k"));
        ui::ParameterSlider* eta = panel->control(QStringLiteral("eta"));
        // A burst of edits through the real controls while the run goes on.
        k->slider()->setFocus();
        for (int i = 0; i < 3; ++i) QTest::keyClick(k->slider(), Qt::Key_PageUp);
        eta->spinBox()->setFocus();
        eta->spinBox()->selectAll();
        QTest::keyClicks(eta->spinBox(), QStringLiteral("2.5"));
        QTest::keyClick(eta->spinBox(), Qt::Key_Enter);
        // Once the worker has applied them all, every control shows what each lane holds.
        QTRY_VERIFY_WITH_TIMEOUT(w.bridge()->appliedParams(0).eta == 2.5 && w.bridge()->appliedParams(1).eta == 2.5,
                                 5000);
        QTRY_COMPARE_WITH_TIMEOUT(w.bridge()->appliedParams(0).k, w.bridge()->scenario().lanes[0].params.k, 5000);
        for (const std::string& name : core::parameterNames(2)) {
            ui::ParameterSlider* c = panel->control(QString::fromStdString(name));
            if (!c) continue;  // the fuzzy peaks and centres are the fuzzy editor's
            const bool fuzzyKey = name == "k1" || name == "s_scale";
            const double held = *core::getParameter(w.bridge()->appliedParams(fuzzyKey ? 1 : 0), name);
            const double step = std::pow(10.0, -c->spinBox()->decimals());
            HSMC_COMPARE_NEAR(
                c->value(), held, 0.5 * step,
                QStringLiteral("%1: shows %2, holds %3").arg(QString::fromStdString(name)).arg(c->value()).arg(held));
        }
        // The simulation reports a value other than the one sent: the panel shows the report.
        core::ControllerParams held = w.bridge()->appliedParams(0);
        held.k = 1.5;
        emit w.bridge()->paramsApplied(0, held);
        QTRY_COMPARE(k->value(), 1.5);
        core::ControllerParams fuzzy = w.bridge()->appliedParams(1);
        fuzzy.fuzzy.centres[0] = 0.9;
        emit w.bridge()->paramsApplied(1, fuzzy);
        QTRY_COMPARE(w.fuzzyEditor()->params().centres[0], 0.9);
        // A refused edit puts back what the simulation holds, not what was typed.
        emit w.parameters()->parameterEdited(ui::Target::Both, QStringLiteral("lambda1"), 0.0);
        QCOMPARE(panel->control(QStringLiteral("lambda1"))->value(), held.lambda[0]);
        QCOMPARE(k->value(), 1.5);
    }

    void cBadgeFollowsTheBound()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        auto* badge = w.findChild<QLabel*>(QStringLiteral("badge_c1"));
        QVERIFY(badge);
        QCOMPARE(badge->property("within").toBool(), true);  // 5.807 < 66.97
        ui::ParameterSlider* c1 = w.parameters()->control(QStringLiteral("c1"));
        c1->spinBox()->setFocus();
        c1->spinBox()->selectAll();
        QTest::keyClicks(c1->spinBox(), QStringLiteral("80"));
        QTest::keyClick(c1->spinBox(), Qt::Key_Enter);
        QCOMPARE(badge->property("within").toBool(), false);  // 80 > c10 = 66.97
    }

    void refusedEditIsShown()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        auto* error = w.findChild<QLabel*>(QStringLiteral("parameterError"));
        QVERIFY(error);
        QVERIFY(!error->isVisible());
        // lambda1 = 0 is refused by core::validate (the slider cannot reach it; the signal path can).
        emit w.parameters()->parameterEdited(ui::Target::Both, QStringLiteral("lambda1"), 0.0);
        QVERIFY(error->isVisible());
        QVERIFY(error->text().contains(QStringLiteral("lambda1")));
        QCOMPARE(w.bridge()->scenario().lanes[0].params.lambda[0],
                 core::Scenario::paper("pendubot").lanes[0].params.lambda[0]);
    }

    void fuzzyEditReachesHrfsmc()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        w.run();
        waitForSamples(w, 10);
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("fuzzyDock"));
        QVERIFY(dock && !dock->isVisible());  // hidden until asked for
        QTest::keyClick(&w, Qt::Key_F);
        QVERIFY(dock->isVisible());
        QVERIFY(w.fuzzyEditor()->isVisible());
        core::FuzzyParams f = w.fuzzyEditor()->params();
        f.peaks[2] = -0.45;
        f.centres[0] = 0.8;
        emit w.fuzzyEditor()->paramsEdited(f);
        QTRY_COMPARE_WITH_TIMEOUT(w.bridge()->appliedParams(1).fuzzy.peaks[2], -0.45, 5000);
        QCOMPARE(w.bridge()->appliedParams(1).fuzzy.centres[0], 0.8);
        // The live S_n marker follows the running HRFSMC.
        QTRY_VERIFY(w.fuzzyEditor()->liveSurface() != 0.0);
        // HSMC_LAB_GRAB=DIR saves what this looks like (for eyeballing the layout; not an assertion).
        if (qEnvironmentVariableIsSet("HSMC_LAB_GRAB")) {
            w.grab().save(qEnvironmentVariable("HSMC_LAB_GRAB") + QStringLiteral("/lab-fuzzy.png"));
        }
    }

    void resetClearsThePlots()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        w.run();
        waitForSamples(w, 100);
        QTest::keyClick(&w, Qt::Key_Space);  // pause
        QTRY_VERIFY(!w.bridge()->status().running);
        QTest::keyClick(&w, Qt::Key_R);
        QTRY_COMPARE(w.plots()->curvePoints(0, 0), std::size_t{0});
        QCOMPARE(w.plots()->curvePoints(0, 1), std::size_t{0});
        QCOMPARE(w.plots()->markCount(), 0);
        // Step: exactly one sample more.
        QTest::keyClick(&w, Qt::Key_S);
        QTRY_COMPARE(w.plots()->curvePoints(0, 0), std::size_t{1});
    }

    void resetShowsTheInitialStateEverywhere()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        auto* view = w.findChild<ui::PlantView*>(QStringLiteral("viewHrsmc"));
        auto* time = w.findChild<QLabel*>(QStringLiteral("simTimeLabel"));
        QVERIFY(view && time);
        w.run();
        waitForSamples(w, 300);
        QTest::keyClick(&w, Qt::Key_Space);  // pause
        QTRY_VERIFY(!w.bridge()->status().running);
        // The status bar shows the time the animation shows (to the millisecond of Ts = 1 ms),
        // not the simulation thread's, which runs ahead of the screen.
        QTRY_COMPARE(time->text(), view->timeText());
        QVERIFY(view->timeText() != QStringLiteral("t = 0.000 s"));
        QVERIFY(std::abs(w.fuzzyEditor()->liveSurface() - 0.308358) > 1e-3);
        QTest::keyClick(&w, Qt::Key_R);
        QTRY_COMPARE(view->timeText(), QStringLiteral("t = 0.000 s"));
        QCOMPARE(time->text(), QStringLiteral("t = 0.000 s"));
        // S_n at the paper's x0 = (0.1, 0.1, −0.1, −0.2): s1 = 5.807·0.1 + 0.1 = 0.6807,
        // s2 = 7.346·(−0.1) − 0.2 = −0.9346, S2 = 1.826·s1 + s2 = 0.308358.
        QVERIFY(std::abs(w.fuzzyEditor()->liveSurface() - 0.308358) < 1e-6);
    }

    void theDataCursorReadsTheSamplesOfBothLanes()
    {
        // Hovering at t shows the value of every curve of the row for both controllers: the
        // numbers core's own run of the same scenario has at that sample.
        const core::Scenario s = core::Scenario::paper("pendubot");
        LabWindow w(s);
        show(w);
        w.run();
        waitForSamples(w, 1500);
        QTest::keyClick(&w, Qt::Key_Space);
        QTRY_VERIFY(!w.bridge()->status().running);

        double x1[2] = {0, 0}, u[2] = {0, 0};
        core::Scenario shorter = s;
        shorter.duration = 1.2;
        core::RunOptions options;
        options.sink = [&](std::uint64_t k, std::span<const core::Sample> lanes) {
            if (k != 1000) return;  // t = 1.000 s at Ts = 1 ms
            for (int lane = 0; lane < 2; ++lane) {
                x1[lane] = lanes[static_cast<std::size_t>(lane)].x[0];
                u[lane] = lanes[static_cast<std::size_t>(lane)].control.u;
            }
        };
        QVERIFY(core::runAndMeasure(shorter, options).finished());

        // The number after "<symbol> = " on the line of a lane.
        auto valueIn = [](const QString& text, const QString& lane, const QString& symbol) {
            for (const QString& line : text.split(QLatin1Char('\n'))) {
                if (!line.startsWith(lane + QLatin1Char(':'))) continue;
                const qsizetype at = line.indexOf(symbol + QStringLiteral(" = "));
                if (at < 0) break;
                return line.mid(at + symbol.size() + 3).section(QLatin1Char(' '), 0, 0).toDouble();
            }
            return std::nan("");
        };
        ui::DataCursor* cursor = w.dataCursor();
        const QString row0 = cursor->readout(0, 1.0004);  // the nearest sample is t = 1.000 s
        QVERIFY2(row0.startsWith(QStringLiteral("t = 1.000 s")), qPrintable(row0));
        const int uRow = static_cast<int>(w.plots()->positionRows());
        const QString rowU = cursor->readout(uRow, 0.9996);
        for (int lane = 0; lane < 2; ++lane) {
            const QString name = lane == 0 ? QStringLiteral("HRSMC") : QStringLiteral("HRFSMC");
            // Five significant digits of the plotted value (a float).
            QVERIFY2(std::abs(valueIn(row0, name, QStringLiteral("x₁")) - x1[lane]) <= 1e-4 * std::abs(x1[lane]) + 1e-9,
                     qPrintable(row0 + QStringLiteral(" | core ") + QString::number(x1[lane], 'g', 17)));
            QVERIFY2(std::abs(valueIn(rowU, name, QStringLiteral("u")) - u[lane]) <= 1e-4 * std::abs(u[lane]) + 1e-9,
                     qPrintable(rowU + QStringLiteral(" | core ") + QString::number(u[lane], 'g', 17)));
        }

        // Hovering a plot puts the line on every plot at the pointer's time, and leaving removes it.
        QwtPlot* plot = w.plots()->plot(0, 0);
        QWidget* canvas = plot->canvas();
        const QPoint at(canvas->width() / 2, canvas->height() / 2);
        QTest::mouseMove(canvas, at);
        QTRY_VERIFY(cursor->time().has_value());
        const double t = plot->invTransform(QwtAxis::XBottom, at.x());
        QVERIFY(std::abs(*cursor->time() - t) < 0.05);
        auto* label = w.plots()->findChild<QLabel*>(QStringLiteral("dataCursorReadout"));
        QVERIFY(label && label->isVisible());
        QVERIFY(w.plots()->rect().contains(label->geometry()));
        QEvent leave(QEvent::Leave);
        QApplication::sendEvent(canvas, &leave);
        QTRY_VERIFY(!cursor->time().has_value());
        QVERIFY(!label->isVisible());
        // A plant switch rebuilds the plots under the pointer (the window still has it over that
        // canvas, which "leaves" as it is destroyed) with the line showing: nothing dangles.
        cursor->moveTo(1.0);
        w.action(QStringLiteral("actionPlant_cart-double-pendulum"))->trigger();
        QTRY_VERIFY(!cursor->time().has_value());
        cursor->moveTo(1.0);
        QVERIFY(cursor->readout(0, 1.0).startsWith(QStringLiteral("t = 1.000 s")));
    }

    void aTruePlantIsShownWhereTheGainsAre()
    {
        // A realistic preset: the panel says the plant is not the model, and the export's caption too.
        const io::PresetResult r =
            io::loadPreset(QStringLiteral(":/presets/cart-double-pendulum-realistic-k1-0.01.json"));
        QVERIFY2(r.ok(), qPrintable(r.error));
        LabWindow w(*r.scenario);
        show(w);
        auto* notice = w.findChild<QLabel*>(QStringLiteral("truePlantNotice"));
        QVERIFY(notice && notice->isVisibleTo(&w));
        QVERIFY2(notice->text().contains(QStringLiteral("m1 +10 %")) &&
                     notice->text().contains(QStringLiteral("|u| ≤ 50 N")),
                 qPrintable(notice->text()));
        QVERIFY(w.document()->changesFromPaper().contains(QStringLiteral("True plant: ")));
        // The paper's case is its own model: no notice.
        w.action(QStringLiteral("actionPlant_pendubot"))->trigger();
        QTRY_COMPARE(w.bridge()->scenario().plant, std::string("pendubot"));
        auto* none = w.findChild<QLabel*>(QStringLiteral("truePlantNotice"));
        QVERIFY(!none || !none->isVisibleTo(&w));
    }

    void switchingPlantReconfiguresTheRows()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        auto* box = w.findChild<QComboBox*>(QStringLiteral("plantBox"));
        QVERIFY(box);
        const int cart = box->findData(QStringLiteral("cart-double-pendulum"));
        QVERIFY(cart >= 0);
        box->setCurrentIndex(cart);
        emit box->activated(cart);
        QCOMPARE(w.plots()->positionRows(), 3);  // x1, x3 and the cart position x5
        QCOMPARE(w.plots()->rowCount(), 5);
        QCOMPARE(w.bridge()->scenario().plant, std::string("cart-double-pendulum"));
        QVERIFY(w.parameters()->control(QStringLiteral("c3")));
        QVERIFY(w.plots()->plot(2, 0)->axisTitle(QwtAxis::YLeft).text().contains(QStringLiteral("(m)")));
        w.run();
        QTRY_VERIFY_WITH_TIMEOUT(w.plots()->curvePoints(2, 0) > 50 && w.plots()->curvePoints(2, 1) > 50, 15000);
        // And back, with a shortcut.
        QTest::keyClick(&w, Qt::Key_1, Qt::ControlModifier);
        QCOMPARE(w.plots()->rowCount(), 4);
    }

    void overlayAndWholeRun()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        w.run();
        waitForSamples(w, 100);
        QTest::keyClick(&w, Qt::Key_O);
        QVERIFY(w.plots()->overlay());
        QVERIFY(!w.plots()->plot(0, 1)->isVisible());
        QCOMPARE(w.plots()->plot(0, 0)->itemList(QwtPlotItem::Rtti_PlotCurve).size(), 2);
        auto* win = w.findChild<QComboBox*>(QStringLiteral("windowBox"));
        win->setCurrentIndex(win->count() - 1);  // whole run
        QCOMPARE(w.plots()->window(), 0.0);
        QTRY_VERIFY(w.plots()->curvePoints(0, 0) > 0);
        QCOMPARE(w.plots()->curvePoints(0, 0), w.plots()->buffer(0).wholeSize());
        QTest::keyClick(&w, Qt::Key_O);
        QVERIFY(w.plots()->plot(0, 1)->isVisible());
    }

    void zoomInOnePlotMovesEveryTimeAxis()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        w.run();
        waitForSamples(w, 300);
        QVERIFY(w.plots()->followingRun());
        // What the zoomer, panner and magnifier do to a plot: set its scales and replot.
        QwtPlot* p = w.plots()->plot(0, 0);
        p->setAxisScale(QwtAxis::XBottom, 0.1, 0.3);
        p->setAxisScale(QwtAxis::YLeft, -0.01, 0.2);
        p->replot();
        QTRY_VERIFY(!w.plots()->followingRun());
        // The time axis of every plot follows, and the row partner takes the same y-range.
        QTRY_COMPARE(w.plots()->plot(2, 1)->axisInterval(QwtAxis::XBottom).minValue(), 0.1);
        QCOMPARE(w.plots()->plot(2, 1)->axisInterval(QwtAxis::XBottom).maxValue(), 0.3);
        QCOMPARE(w.plots()->plot(0, 1)->axisInterval(QwtAxis::YLeft).maxValue(), 0.2);
        // The status bar says the view is held, with a button that follows again.
        auto* follow = w.findChild<QToolButton*>(QStringLiteral("followButton"));
        QVERIFY(follow);
        QTRY_VERIFY(follow->isVisible());
        // Reset zoom (Z): back to the scrolling window.
        QTest::keyClick(&w, Qt::Key_Z);
        QVERIFY(w.plots()->followingRun());
        QTRY_VERIFY(w.plots()->plot(2, 1)->axisInterval(QwtAxis::XBottom).maxValue() >= 10.0);
        QTRY_VERIFY(!follow->isVisible());
        // Held again, the button resumes like Z.
        p->setAxisScale(QwtAxis::XBottom, 0.1, 0.3);
        p->replot();
        QTRY_VERIFY(!w.plots()->followingRun());
        QTRY_VERIFY(follow->isVisible());
        QTest::mouseClick(follow, Qt::LeftButton);
        QVERIFY(w.plots()->followingRun());
        QTRY_VERIFY(!follow->isVisible());
    }

    void closingDuringARunStopsTheThread()
    {
        auto* w = new LabWindow(core::Scenario::paper("pendubot"));
        show(*w);
        w->setRate(0.0);  // as fast as possible: the worker is busy when we close
        w->run();
        waitForSamples(*w, 100);
        QPointer<ui::SimulationBridge> bridge = w->bridge();
        QVERIFY(w->close());
        delete w;  // joins the simulation thread
        QVERIFY(bridge.isNull());
    }

    void anExportedRunReplaysWithItsEdits()
    {
        // The event log is the one record of a live run's edits: the exported CSV's preset carries
        // them, and running that preset again (core's runAndMeasure, what hsmc-cli run does) gives
        // the same rows, bit for bit — edits included, at the samples the lab applied them.
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        w.setRate(0.0);
        w.run();
        waitForSamples(w, 200);
        QDoubleSpinBox* spin = w.parameters()->control(QStringLiteral("k"))->spinBox();
        spin->setFocus();
        spin->selectAll();
        QTest::keyClicks(spin, QStringLiteral("2.5"));
        QTest::keyClick(spin, Qt::Key_Enter);
        QTRY_COMPARE_WITH_TIMEOUT(w.bridge()->appliedParams(1).k, 2.5, 5000);
        const double editedAt = w.bridge()->status().simTime;
        QTRY_VERIFY_WITH_TIMEOUT(w.bridge()->status().simTime > editedAt + 0.3, 15000);
        w.pause();
        QTRY_VERIFY(!w.bridge()->status().running);
        QTest::qWait(100);                                         // the last frame drained into the recording
        QCOMPARE(w.bridge()->status().dropped, std::uint64_t{0});  // as fast as possible: nothing lost

        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("run.csv"));
        QVERIFY(w.exportRunCsv(csv));
        const io::PresetResult preset = io::presetFromCsvComments(csv);
        QVERIFY2(preset.ok(), qPrintable(preset.error));
        QVERIFY(!preset.events.empty());

        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QList<QByteArray> rows;
        for (const QByteArray& line : f.readAll().split('\n'))
            if (!line.isEmpty() && !line.startsWith('#')) rows << line;
        rows.removeFirst();          // the header
        QVERIFY(rows.size() > 600);  // two lanes, more than 0.3 s at Ts = 1 ms

        core::Scenario s = *preset.scenario;
        s.duration = s.sim.ts * static_cast<double>(rows.size() / 2 - 1);
        std::ostringstream replayed;
        core::CsvWriter writer(replayed, core::makePlant(s.plant)->subsystems(), {"controller"});
        const std::string names[2] = {"HRSMC", "HRFSMC"};
        core::RunOptions options;
        options.events = &preset.events;
        options.sink = [&](std::uint64_t, std::span<const core::Sample> lanes) {
            for (std::size_t i = 0; i < lanes.size(); ++i) writer.writeRow(lanes[i], std::span(&names[i], 1));
        };
        const core::RunResult r = core::runAndMeasure(s, options);
        QVERIFY2(r.finished(), r.message.c_str());
        const QList<QByteArray> again = QByteArray::fromStdString(replayed.str()).split('\n');
        for (qsizetype i = 0; i < rows.size(); ++i)
            QVERIFY2(i < again.size() && rows[i] == again[i],
                     qPrintable(QStringLiteral("row %1: lab %2 | replay %3")
                                    .arg(i)
                                    .arg(QString::fromUtf8(rows[i]), QString::fromUtf8(again.value(i)))));
    }

    void reproductionRunsInProcessAndCancels()
    {
        // Simulation ▸ Reproduce: the lab's prompts answer (a folder, the short runs); the work runs
        // in this process behind a non-modal progress dialog, the window keeps answering, and a
        // cancel ends it with "did not finish" (and never a report).
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        QTemporaryDir dir;
        int asked = 0;
        w.prompts().directory = [&](const QString&) { return dir.path(); };
        w.prompts().ask = [&](const QString&, const QString&, QMessageBox::StandardButtons,
                              QMessageBox::StandardButton) {
            ++asked;
            return QMessageBox::No;  // the quick look
        };
        QString warned;
        w.prompts().warn = [&](const QString&, const QString& text) { warned = text; };
        QString informed;
        w.prompts().inform = [&](const QString&, const QString& text) { informed = text; };
        w.action(QStringLiteral("actionReproduce"))->trigger();
        QCOMPARE(asked, 1);
        QProgressDialog* progress = nullptr;
        QTRY_VERIFY((progress = w.findChild<QProgressDialog*>(QStringLiteral("reproduceProgress"))) != nullptr);
        QVERIFY(progress->isVisible());
        QVERIFY(progress->windowModality() == Qt::NonModal);
        w.run();  // the lab still simulates meanwhile
        waitForSamples(w, 50);
        auto* cancel = progress->findChild<QPushButton*>();
        QVERIFY(cancel);
        QTest::mouseClick(cancel, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(w.statusBar()->currentMessage().contains(QStringLiteral("did not finish")), 60000);
        QVERIFY2(warned.isEmpty(), qPrintable(warned));
        QVERIFY2(informed.contains(QStringLiteral("cancel"), Qt::CaseInsensitive), qPrintable(informed));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("report.md"))));
    }
};

QTEST_MAIN(TestLabWindow)
#include "tst_labwindow.moc"
