// SPDX-License-Identifier: MIT
// The lab's Tune window on the offscreen platform, with the lab beside it: a short tuning runs to
// the end and its best-cost curve has one point per evaluation and never rises; Cancel stops a
// long tuning early while the GUI's event loop keeps turning; Apply puts exactly the tuned values
// into the lab's lane as one undoable edit (one Undo restores the values before); NSGA-II's front
// is non-dominated (checked pairwise here) and a click on a front point chooses that evaluation.
#include "EditHistory.h"
#include "LabTuning.h"
#include "LabWindow.h"
#include "TuneConvergencePlot.h"
#include "TuneForm.h"
#include "TuneJob.h"
#include "TuneParetoPlot.h"
#include "TunePointPanel.h"
#include "TuneWindow.h"

#include "control/ControllerParams.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>

#include <algorithm>
#include <set>

using namespace hsmc;
using hsmc::ui::LabWindow;
using hsmc::ui::TuneWindow;

namespace {
constexpr int kTuneTimeoutMs = 240000;  // a generous bound on a slow, shared machine; not a timing test

TuneWindow* openWindow(LabWindow& lab)
{
    lab.action(QStringLiteral("actionTune"))->trigger();
    return lab.findChild<TuneWindow*>(QStringLiteral("tuneWindow"));
}

/// A tiny CMA-ES tuning of HRFSMC's c1 and k on 1 s runs: 8 candidates × (1 + 1 generation).
void tinyTuning(TuneWindow* w)
{
    ui::TuneForm* f = w->form();
    f->controllerBox()->setCurrentIndex(f->controllerBox()->findData(QStringLiteral("hrfsmc")));
    f->setFree({QStringLiteral("c1"), QStringLiteral("k")});
    f->setCost({{core::TuneMetric::Iae, 1.0}});
    f->setAlgorithm(core::TuneAlgorithm::Cmaes);
    f->budgetBox()->setValue(16);
    f->robustBox()->setValue(0);
    f->seedBox()->setValue(3);
    f->durationBox()->setValue(1.0);
}

bool runToEnd(TuneWindow* w)
{
    QSignalSpy done(w, &TuneWindow::tuningFinished);
    QTest::mouseClick(w->runButton(), Qt::LeftButton);
    return done.wait(kTuneTimeoutMs) && done.count() == 1 && !done.at(0).at(0).toBool() && w->result();
}

bool dominates(const std::vector<double>& a, const std::vector<double>& b)
{
    return a[0] <= b[0] && a[1] <= b[1] && (a[0] < b[0] || a[1] < b[1]);
}
}  // namespace

class TestTuneWindow : public QObject {
    Q_OBJECT
private slots:
    void opensFromTheMenuWithTheLabsScenario();
    void shortTuningRunsToTheEndWithANonIncreasingCurve();
    void cancelStopsTheTuningWhileTheGuiRuns();
    void applySetsTheTunedValuesAsOneUndoableEdit();
    void bothControllersTakeTheSharedSurfacesInOneEdit();
    void clickingAParetoPointChoosesThatEvaluation();
    void aFrontPointClickedWhileRunningIsPreviewed();
    void aFormWithNothingFreeIsRefusedWithAMessage();
    void untouchedRangesAreTheTunersDefaultsAndTypedOnesAreKept();
    void peaksFreedTogetherStayOrdered();
    void screenshot();
};

void TestTuneWindow::opensFromTheMenuWithTheLabsScenario()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    TuneWindow* w = openWindow(lab);
    QVERIFY(w);
    QVERIFY(w->isVisible());
    QVERIFY(w->isWindow());
    QVERIFY(!w->isModal());
    // Each of the lab's two controllers can be tuned, or both together: three choices.
    QCOMPARE(w->form()->controllerBox()->count(), 3);
    QVERIFY(w->form()->controllerBox()->findData(QStringLiteral("both")) >= 0);
    QString error;
    const auto setup = w->form()->setup(&error);
    QVERIFY2(setup, qPrintable(error));
    QCOMPARE(setup->base.plant, std::string("pendubot"));
    QCOMPARE(setup->base.duration, lab.bridge()->scenario().duration);
    QCOMPARE(openWindow(lab), w);  // the same window again, not a second one
}

void TestTuneWindow::shortTuningRunsToTheEndWithANonIncreasingCurve()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    TuneWindow* w = openWindow(lab);
    tinyTuning(w);
    QVERIFY(runToEnd(w));
    const core::TuneResult& r = *w->result();
    QVERIFY(!r.cancelled);
    // The schedule of a 16-evaluation budget: a population of 8 (the smallest) and one generation.
    QCOMPARE(r.population, std::size_t{8});
    QCOMPARE(r.generations, std::size_t{1});
    QCOMPARE(r.evaluations.size(), std::size_t{16});
    const QwtPlotCurve* curve = w->convergence()->curve();
    QCOMPARE(curve->dataSize(), r.evaluations.size());  // one point per evaluation
    double lowest = r.evaluations[0].cost.cost;
    for (std::size_t i = 0; i < curve->dataSize(); ++i) {
        const QPointF p = curve->sample(static_cast<int>(i));
        QCOMPARE(p.x(), static_cast<double>(i + 1));
        lowest = std::min(lowest, r.evaluations[i].cost.cost);
        QCOMPARE(p.y(), lowest);  // the best so far: the running minimum of the costs
        if (i > 0) QVERIFY(p.y() <= curve->sample(static_cast<int>(i) - 1).y());
    }
    QCOMPARE(curve->sample(static_cast<int>(curve->dataSize()) - 1).y(), r.evaluations[r.best].cost.cost);
    QCOMPARE(w->progressBar()->value(), 16);
    QVERIFY(w->runButton()->isEnabled());
    QVERIFY(!w->cancelButton()->isEnabled());
    QVERIFY(w->applyButton()->isEnabled());
    QCOMPARE(w->chosen(), std::optional<std::size_t>(r.best));
}

void TestTuneWindow::cancelStopsTheTuningWhileTheGuiRuns()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    lab.run();  // the lab's live simulation runs meanwhile
    TuneWindow* w = openWindow(lab);
    tinyTuning(w);
    w->form()->budgetBox()->setValue(4000);
    w->form()->robustBox()->setValue(4);
    w->form()->durationBox()->setValue(5.0);
    int ticks = 0;
    QTimer tick;
    connect(&tick, &QTimer::timeout, this, [&ticks] { ++ticks; });
    tick.start(5);
    QSignalSpy batches(w->job(), &ui::TuneJob::evaluations);
    QSignalSpy done(w, &TuneWindow::tuningFinished);
    QTest::mouseClick(w->runButton(), Qt::LeftButton);
    QVERIFY(w->isRunning());
    QVERIFY(!w->runButton()->isEnabled());
    QVERIFY(batches.wait(kTuneTimeoutMs));
    QVERIFY(ticks > 0);  // the event loop turned while the first batch ran
    QTest::mouseClick(w->cancelButton(), Qt::LeftButton);
    QVERIFY(done.wait(kTuneTimeoutMs));
    QVERIFY(done.at(0).at(0).toBool());  // cancelled
    QVERIFY(!w->isRunning());
    QVERIFY(w->result());
    QVERIFY(w->result()->cancelled);
    QVERIFY(w->result()->evaluations.size() < std::size_t{4000});
    QCOMPARE(w->convergence()->curve()->dataSize(), w->result()->evaluations.size());
    QVERIFY(w->applyButton()->isEnabled());  // the best so far can be applied
}

void TestTuneWindow::applySetsTheTunedValuesAsOneUndoableEdit()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    TuneWindow* w = openWindow(lab);
    tinyTuning(w);
    w->form()->setFree({QStringLiteral("c1"), QStringLiteral("c2"), QStringLiteral("k"), QStringLiteral("k1")});
    QVERIFY(runToEnd(w));
    const core::TuneResult& r = *w->result();
    const core::Scenario before = lab.bridge()->scenario();
    const std::size_t lane = *core::findLane(before, "hrfsmc");
    QUndoStack* undo = lab.tuning()->history()->stack();
    const int steps = undo->count();
    QTest::mouseClick(w->applyButton(), Qt::LeftButton);
    QCOMPARE(undo->count(), steps + 1);  // one edit, however many parameters
    const core::ControllerParams& got = lab.bridge()->scenario().lanes[lane].params;
    const core::ControllerParams& tuned = r.tuned.lanes[w->running().lane].params;
    QCOMPARE(r.parameters, (std::vector<std::string>{"c1", "c2", "k", "k1"}));
    for (std::size_t i = 0; i < r.parameters.size(); ++i) {
        QCOMPARE(core::getParameter(got, r.parameters[i]), std::optional<double>(r.evaluations[r.best].values[i]));
        QCOMPARE(core::getParameter(got, r.parameters[i]), core::getParameter(tuned, r.parameters[i]));
    }
    QCOMPARE(got.c[0], tuned.c[0]);
    QCOMPARE(got.c[1], tuned.c[1]);
    QCOMPARE(got.k, tuned.k);
    QCOMPARE(got.fuzzy.k1, tuned.fuzzy.k1);
    // Everything not tuned is as it was: the other lane whole, this lane's other parameters.
    for (std::size_t l = 0; l < before.lanes.size(); ++l)
        for (const std::string& name : core::parameterNames(before.lanes[l].params.n)) {
            if (l == lane && std::find(r.parameters.begin(), r.parameters.end(), name) != r.parameters.end()) continue;
            QCOMPARE(core::getParameter(lab.bridge()->scenario().lanes[l].params, name),
                     core::getParameter(before.lanes[l].params, name));
        }
    // At least one value moved (else the test below proves nothing): the best of 16 is not the base.
    bool moved = false;
    for (const std::string& name : r.parameters)
        moved = moved || core::getParameter(got, name) != core::getParameter(before.lanes[lane].params, name);
    QVERIFY(moved);
    undo->undo();
    for (std::size_t l = 0; l < before.lanes.size(); ++l)
        for (const std::string& name : core::parameterNames(before.lanes[l].params.n))
            QCOMPARE(core::getParameter(lab.bridge()->scenario().lanes[l].params, name),
                     core::getParameter(before.lanes[l].params, name));
}

void TestTuneWindow::bothControllersTakeTheSharedSurfacesInOneEdit()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    TuneWindow* w = openWindow(lab);
    tinyTuning(w);
    ui::TuneForm* f = w->form();
    f->controllerBox()->setCurrentIndex(f->controllerBox()->findData(QStringLiteral("both")));
    QVERIFY(f->controllerBox()->currentIndex() >= 0);
    // The list says whose each parameter is: eta is HRSMC's own, k1 HRFSMC's, c1 shared.
    QStringList labels;
    for (int r = 0; r < f->freeTable()->rowCount(); ++r) labels << f->freeTable()->item(r, 0)->text();
    QVERIFY2(labels.contains(QStringLiteral("c1 (shared)")), qPrintable(labels.join(", ")));
    QVERIFY(labels.contains(QStringLiteral("eta (HRSMC only)")));
    QVERIFY(labels.contains(QStringLiteral("k1 (HRFSMC only)")));
    f->setFree({QStringLiteral("c1"), QStringLiteral("k"), QStringLiteral("eta"), QStringLiteral("k1")});
    QVERIFY(runToEnd(w));
    const core::TuneResult& r = *w->result();
    QCOMPARE(r.parameters, (std::vector<std::string>{"c1", "k", "eta", "k1"}));
    const core::Scenario before = lab.bridge()->scenario();
    const std::size_t a = *core::findLane(before, "hrsmc"), b = *core::findLane(before, "hrfsmc");
    QUndoStack* undo = lab.tuning()->history()->stack();
    const int steps = undo->count();
    QVERIFY(w->apply());
    QCOMPARE(undo->count(), steps + 1);  // both lanes in one edit
    const core::ControllerParams& ga = lab.bridge()->scenario().lanes[a].params;
    const core::ControllerParams& gb = lab.bridge()->scenario().lanes[b].params;
    const std::vector<double>& v = r.evaluations[r.best].values;
    // The best of 16 is not the base (else the checks below prove nothing).
    QVERIFY(v[0] != before.lanes[a].params.c[0] && v[3] != before.lanes[b].params.fuzzy.k1);
    QCOMPARE(ga.c[0], v[0]);
    QCOMPARE(gb.c[0], v[0]);
    QCOMPARE(ga.k, v[1]);
    QCOMPARE(gb.k, v[1]);
    QCOMPARE(ga.eta, v[2]);                                  // HRSMC's own
    QCOMPARE(gb.eta, before.lanes[b].params.eta);            // HRFSMC does not read it: as it was
    QCOMPARE(gb.fuzzy.k1, v[3]);                             // HRFSMC's own
    QCOMPARE(ga.fuzzy.k1, before.lanes[a].params.fuzzy.k1);  // HRSMC does not read it: as it was
    undo->undo();
    for (std::size_t l = 0; l < before.lanes.size(); ++l)
        for (const std::string& name : core::parameterNames(before.lanes[l].params.n))
            QCOMPARE(core::getParameter(lab.bridge()->scenario().lanes[l].params, name),
                     core::getParameter(before.lanes[l].params, name));
}

void TestTuneWindow::clickingAParetoPointChoosesThatEvaluation()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    TuneWindow* w = openWindow(lab);
    tinyTuning(w);
    w->form()->setAlgorithm(core::TuneAlgorithm::Nsga2);
    // Two objectives in conflict: tracking error against control energy.
    w->form()->setCost({{core::TuneMetric::Iae, 1.0}, {core::TuneMetric::IntegralU2, 1.0}});
    w->form()->budgetBox()->setValue(32);
    w->form()->durationBox()->setValue(2.0);
    QVERIFY(runToEnd(w));
    const core::TuneResult& r = *w->result();
    ui::TuneParetoPlot* plot = w->pareto();
    QCOMPARE(plot->allCurve()->dataSize(), r.evaluations.size());  // every evaluation, grey
    // The live front (pagmo's 2-D front) is the tuner's front, and non-dominated by every evaluation.
    QCOMPARE(std::set<std::size_t>(plot->front().begin(), plot->front().end()),
             std::set<std::size_t>(r.pareto.begin(), r.pareto.end()));
    QCOMPARE(plot->frontCurve()->dataSize(), r.pareto.size());
    for (const std::size_t i : r.pareto)
        for (const core::TuneEvaluation& e : r.evaluations)
            QVERIFY(!dominates(e.cost.objectives, r.evaluations[i].cost.objectives));
    QVERIFY(r.pareto.size() >= 2);  // two objectives in conflict: more than one compromise
    // A front point other than the one chosen at the end (the best).
    std::size_t pick = r.pareto.front();
    for (const std::size_t i : r.pareto)
        if (i != r.best) pick = i;
    QVERIFY(pick != r.best);
    QCOMPARE(w->chosen(), std::optional<std::size_t>(r.best));
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    QTest::mouseClick(plot->canvas(), Qt::LeftButton, {}, plot->canvasPosition(pick).toPoint());
    QCOMPARE(w->chosen(), std::optional<std::size_t>(pick));
    QVERIFY(w->point()->text().contains(QStringLiteral("Evaluation %1").arg(pick + 1)));
    const core::Scenario before = lab.bridge()->scenario();
    QVERIFY(w->apply());
    const core::ControllerParams& got = lab.bridge()->scenario().lanes[*core::findLane(before, "hrfsmc")].params;
    for (std::size_t i = 0; i < r.parameters.size(); ++i)
        QCOMPARE(core::getParameter(got, r.parameters[i]), std::optional<double>(r.evaluations[pick].values[i]));
}

void TestTuneWindow::aFrontPointClickedWhileRunningIsPreviewed()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    TuneWindow* w = openWindow(lab);
    tinyTuning(w);
    w->form()->setAlgorithm(core::TuneAlgorithm::Nsga2);
    w->form()->setCost({{core::TuneMetric::Iae, 1.0}, {core::TuneMetric::IntegralU2, 1.0}});
    w->form()->budgetBox()->setValue(100000);
    w->form()->durationBox()->setValue(2.0);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    QSignalSpy batches(w->job(), &ui::TuneJob::evaluations);
    QSignalSpy done(w, &TuneWindow::tuningFinished);
    QVERIFY(w->runTuning());
    QVERIFY(batches.wait(kTuneTimeoutMs));
    QVERIFY(w->isRunning());
    ui::TuneParetoPlot* plot = w->pareto();
    QVERIFY(!plot->front().empty());
    const std::size_t pick = plot->front().back();
    const std::vector<double> values = w->evaluations()[pick].values;  // copied: the tuning goes on
    QTest::mouseClick(plot->canvas(), Qt::LeftButton, {}, plot->canvasPosition(pick).toPoint());
    QCOMPARE(w->chosen(), std::optional<std::size_t>(pick));
    QVERIFY(w->point()->text().contains(QStringLiteral("Evaluation %1").arg(pick + 1)));
    QVERIFY(w->applyButton()->isEnabled());
    w->cancel();
    QVERIFY(done.wait(kTuneTimeoutMs));
    // The evaluation delivered live is the result's.
    QVERIFY(w->result());
    QCOMPARE(w->result()->evaluations[pick].values, values);
}

void TestTuneWindow::aFormWithNothingFreeIsRefusedWithAMessage()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    TuneWindow* w = openWindow(lab);
    tinyTuning(w);
    w->form()->setFree({});
    QVERIFY(!w->runTuning());
    QVERIFY(!w->isRunning());
    QVERIFY(w->messageLabel()->text().contains(QStringLiteral("free parameter")));
    // A budget below two populations: core's own reason, shown.
    tinyTuning(w);
    w->form()->budgetBox()->setValue(10);
    QVERIFY(!w->runTuning());
    QVERIFY(w->messageLabel()->text().contains(QStringLiteral("too small")));
}

void TestTuneWindow::untouchedRangesAreTheTunersDefaultsAndTypedOnesAreKept()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    TuneWindow* w = openWindow(lab);
    tinyTuning(w);
    QTableWidget* t = w->form()->freeTable();
    int c1 = -1;
    for (int r = 0; r < t->rowCount(); ++r)
        if (t->item(r, 0)->data(Qt::UserRole).toString() == QStringLiteral("c1")) c1 = r;
    QVERIFY(c1 >= 0);
    QString error;
    auto s = w->form()->setup(&error);
    QVERIFY2(s, qPrintable(error));
    QCOMPARE(s->free.size(), std::size_t{2});
    QCOMPARE(s->free[0].name, std::string("c1"));
    QVERIFY(!s->free[0].lo && !s->free[0].hi);  // untouched: the tuner's own range, not a rounded copy
    t->item(c1, 1)->setText(QStringLiteral("4.5"));
    s = w->form()->setup(&error);
    QVERIFY2(s, qPrintable(error));
    QCOMPARE(s->free[0].lo, std::optional<double>(4.5));
    QVERIFY(!s->free[0].hi);
    // A From that is not a number: refused with the parameter's name, nothing runs.
    t->item(c1, 1)->setText(QStringLiteral("four"));
    QVERIFY(!w->runTuning());
    QVERIFY(!w->isRunning());
    QVERIFY(w->messageLabel()->text().contains(QStringLiteral("c1")));
    // Past the Pendubot's slope bound c1 < c10: core's reason, shown, nothing clamped.
    t->item(c1, 1)->setText(QStringLiteral("4"));
    t->item(c1, 2)->setText(QStringLiteral("100"));
    QVERIFY(!w->runTuning());
    QVERIFY(w->messageLabel()->text().contains(QStringLiteral("c10")));
}

void TestTuneWindow::peaksFreedTogetherStayOrdered()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    TuneWindow* w = openWindow(lab);
    tinyTuning(w);
    w->form()->setFree({QStringLiteral("peaks")});
    QVERIFY(runToEnd(w));
    const core::TuneResult& r = *w->result();
    QCOMPARE(r.parameters, (std::vector<std::string>{"p1", "p2", "p3", "p4", "p5", "p6", "p7"}));
    // Fuzzy sets must keep their order: every candidate's peaks increase.
    for (const core::TuneEvaluation& e : r.evaluations)
        for (std::size_t j = 1; j < e.values.size(); ++j) QVERIFY(e.values[j] > e.values[j - 1]);
    QVERIFY(w->apply());
    const core::ControllerParams& got = lab.bridge()->scenario().lanes[*core::findLane(r.tuned, "hrfsmc")].params;
    for (std::size_t j = 0; j < 7; ++j) QCOMPARE(got.fuzzy.peaks[j], r.evaluations[r.best].values[j]);
}

// Not a check: with HSMC_SCREENSHOT=file.png (and HSMC_SCREENSHOT_SIZE=WxH, default 1366x768), the
// Tune window after an NSGA-II tuning of HRFSMC on the Pendubot, a front point chosen, for people.
void TestTuneWindow::screenshot()
{
    const QString path = qEnvironmentVariable("HSMC_SCREENSHOT");
    if (path.isEmpty()) QSKIP("HSMC_SCREENSHOT is not set");
    const QStringList size = qEnvironmentVariable("HSMC_SCREENSHOT_SIZE", QStringLiteral("1366x768")).split('x');
    LabWindow lab(core::Scenario::paper("pendubot"));
    TuneWindow* w = openWindow(lab);
    w->resize(size.value(0).toInt(), size.value(1).toInt());
    QVERIFY(QTest::qWaitForWindowExposed(w));
    ui::TuneForm* f = w->form();
    f->controllerBox()->setCurrentIndex(
        f->controllerBox()->findData(qEnvironmentVariable("HSMC_SCREENSHOT_CONTROLLER", QStringLiteral("hrfsmc"))));
    f->setAlgorithm(core::TuneAlgorithm::Nsga2);
    f->setCost({{core::TuneMetric::SettlingTime, 1.0}, {core::TuneMetric::Chattering, 1.0}});
    f->budgetBox()->setValue(qEnvironmentVariableIntValue("HSMC_SCREENSHOT_BUDGET") > 0
                                 ? qEnvironmentVariableIntValue("HSMC_SCREENSHOT_BUDGET")
                                 : 400);
    f->robustBox()->setValue(qEnvironmentVariableIntValue("HSMC_SCREENSHOT_DRAWS"));
    QVERIFY(runToEnd(w));
    const core::TuneResult& r = *w->result();
    if (r.pareto.size() > 2) w->choose(r.pareto[r.pareto.size() / 2]);
    QTest::qWait(300);
    QVERIFY(w->grab().save(path));
}

QTEST_MAIN(TestTuneWindow)
#include "tst_tunewindow.moc"
