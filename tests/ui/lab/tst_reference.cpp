// SPDX-License-Identifier: MIT
// The reference run and the choice of plotted signals: the reference's copy of a long run is
// bounded and keeps its envelope; then in the real lab window (offscreen):
// - a reset keeps the finished run as a reference: a pale curve under every live curve of every
//   plot, its envelope the run's own (from the exported CSV), its memory bounded, and beside the
//   live metrics that run's whole-run measures — equal to the ones worked out here from the CSV
//   by the textbook definitions (rectangle rule on the ZOH grid, the 2 % band);
// - it survives a zoom, the whole-run window and the overlay; "Clear reference" removes it; a
//   plant switch drops it, a preset of the same plant keeps it; G keeps the run while it goes on;
// - the signals of a row chosen in its plot's menu are undoable, saved in the preset ("plots") and come
//   back when it is opened; a file naming an unknown signal is refused, naming it; a file without
//   "plots" opens on the default rows.
#include "EditHistory.h"
#include "LabDriving.h"
#include "LabTuning.h"
#include "LabWindow.h"
#include "MetricsTable.h"
#include "ParameterPanel.h"
#include "ParameterSlider.h"
#include "PlotPanel.h"
#include "PlotRows.h"
#include "ReferenceRun.h"
#include "ReferenceTrace.h"
#include "TraceBuffer.h"

#include "io/Csv.h"
#include "io/Preset.h"
#include "plants/Plant.h"
#include "sim/Scenario.h"
#include "sim/Signals.h"

#include <QAction>
#include <QComboBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenu>
#include <QPen>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <qwt_plot.h>
#include <qwt_plot_curve.h>

#include <cmath>
#include <fstream>
#include <limits>

using namespace hsmc;
using hsmc::ui::LabWindow;

namespace {

// One lane's trace from the lab's CSV export, and its measures by their definitions.
struct LaneTrace {
    std::vector<double> t, u;
    std::vector<std::vector<double>> x;  // per state
};

LaneTrace laneFromCsv(const core::CsvTable& table, const std::string& controller, int states)
{
    LaneTrace tr;
    tr.x.resize(static_cast<std::size_t>(states));
    // rows hold the numeric columns only: the header's index less the text column before it
    auto col = [&](const std::string& name) {
        const auto it = std::find(table.header.begin(), table.header.end(), name);
        return static_cast<std::size_t>(it - table.header.begin()) - 1;
    };
    const std::size_t ct = col("t"), cu = col("u");
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        if (table.text[r].at(0) != controller) continue;
        tr.t.push_back(table.rows[r][ct]);
        tr.u.push_back(table.rows[r][cu]);
        for (int j = 0; j < states; ++j) tr.x[j].push_back(table.rows[r][col("x" + std::to_string(j + 1))]);
    }
    return tr;
}

double peakAbs(const std::vector<double>& v)
{
    double m = 0.0;
    for (double a : v) m = std::max(m, std::abs(a));
    return m;
}

// ∫|v| dt (or ∫v² dt) with each sample held until the next one.
double heldIntegral(const LaneTrace& tr, const std::vector<double>& v, bool squared)
{
    double s = 0.0;
    for (std::size_t k = 1; k < tr.t.size(); ++k)
        s += (squared ? v[k - 1] * v[k - 1] : std::abs(v[k - 1])) * (tr.t[k] - tr.t[k - 1]);
    return s;
}

// The 2 % settling time of the positions x1, x3, …: from the first sample to the last one outside
// 2 % of the position's peak; NaN when one is still outside at the last sample.
double settlingAll(const LaneTrace& tr)
{
    double worst = 0.0;
    for (std::size_t j = 0; j < tr.x.size(); j += 2) {
        const double band = 0.02 * peakAbs(tr.x[j]);
        double last = tr.t.front();
        for (std::size_t k = 0; k < tr.t.size(); ++k)
            if (std::abs(tr.x[j][k]) > band) last = tr.t[k];
        if (last >= tr.t.back()) return std::numeric_limits<double>::quiet_NaN();
        worst = std::max(worst, last - tr.t.front());
    }
    return worst;
}

bool close(double a, double b)
{
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

}  // namespace

class TestReference : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QStringList warnings_;
    QString nextFile_;

    std::unique_ptr<LabWindow> makeWindow(const core::Scenario& s)
    {
        auto w = std::make_unique<LabWindow>(s);
        w->prompts().warn = [this](const QString&, const QString& text) { warnings_ << text; };
        w->prompts().file = [this](const QString&, const QString&, bool, const QString&) { return nextFile_; };
        w->resize(1366, 768);
        w->show();
        if (!QTest::qWaitForWindowExposed(w.get())) return nullptr;
        return w;
    }
    // Runs to the scenario's duration as fast as possible; waits until the plots hold every sample
    // (t = 0, Ts, …, duration: duration / Ts + 1 of them).
    static void runToEnd(LabWindow& w)
    {
        const core::Scenario& s = w.bridge()->scenario();
        const auto samples = static_cast<std::size_t>(std::llround(s.duration / s.sim.ts)) + 1;
        w.action(QStringLiteral("actionDuration"))->setChecked(true);
        w.setRate(0.0);
        w.run();
        QTRY_VERIFY_WITH_TIMEOUT(
            w.plots()->buffer(0).totalAdded() == samples && w.plots()->buffer(1).totalAdded() == samples, 30000);
    }
    static core::Scenario shortPendubot(double duration)
    {
        core::Scenario s = core::Scenario::paper("pendubot");
        s.duration = duration;
        return s;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(dir_.isValid());
    }
    void init() { warnings_.clear(); }

    void aLongRunsReferenceIsBounded()
    {
        // 200 s at 1 kHz of the cart double pendulum's signals, a 10 s window: the copy keeps the
        // whole run within its bound, in time order, with a chattering u's envelope exactly ±1.5
        // and x1 = sin(t) to within what a bucket's width lets it move (|d sin/dt| ≤ 1).
        const auto plant = core::makePlant("cart-double-pendulum");
        ui::TraceBuffer buffer(core::signalCatalog(*plant), 10.0, 1e-3);
        core::Sample s;
        for (int k = 0; k <= 200000; ++k) {
            s.t = k * 1e-3;
            s.x[0] = std::sin(s.t);
            s.control.u = (k % 2 == 0) ? 1.5 : -1.5;
            buffer.add(s);
        }
        const ui::ReferenceTrace ref = ui::ReferenceTrace::fromBuffer(buffer);
        QCOMPARE(ref.endTime(), 200.0);
        QVERIFY2(ref.pointCount() <= ref.catalog().size() * (2 * 4096 + 2 * 4096 + 3),
                 qPrintable(QString::number(ref.pointCount())));
        const std::vector<QPointF>& x1 = ref.points(ref.signalIndex("x1"));
        QVERIFY(x1.size() > 4096);  // the buckets before the window and the window's columns
        for (std::size_t i = 1; i < x1.size(); ++i) QVERIFY(x1[i].x() >= x1[i - 1].x());
        const double slack = buffer.bucketWidth() + 1e-6;  // how far sin moves within a bucket
        for (const QPointF& p : x1) QVERIFY(std::abs(p.y() - std::sin(p.x())) <= slack);
        double lo = 0.0, hi = 0.0;
        QVERIFY(ref.range(ref.signalIndex("u"), 0.0, 200.0, lo, hi));
        QCOMPARE(lo, -1.5);
        QCOMPARE(hi, 1.5);
        QVERIFY(ref.range(ref.signalIndex("u"), 195.0, 196.0, lo, hi));  // in the window's part too
        QCOMPARE(lo, -1.5);
        QCOMPARE(hi, 1.5);
        // Nothing ran: no reference.
        QVERIFY(ui::ReferenceTrace::fromBuffer(ui::TraceBuffer(core::signalCatalog(*plant))).empty());
    }

    void resetKeepsTheRunAsReference()
    {
        auto w = makeWindow(shortPendubot(1.5));
        QVERIFY(w);
        QVERIFY(!w->plots()->hasReference());
        runToEnd(*w);
        if (QTest::currentTestFailed()) return;
        const QString csv = dir_.filePath(QStringLiteral("run.csv"));
        QVERIFY(w->exportRunCsv(csv));
        // An edit at the end: the live measures now start there; the reference's still cover it all.
        test::typeInto(w->parameters()->control(QStringLiteral("c1"))->spinBox(), QStringLiteral("6"));
        QTRY_VERIFY(w->metrics()->spanStart(0) > 1.0 && w->metrics()->spanStart(1) > 1.0);
        w->action(QStringLiteral("actionReset"))->trigger();

        ui::PlotPanel* plots = w->plots();
        QVERIFY(plots->hasReference());
        QVERIFY(w->reference()->active());
        // Every curve of every plot has its reference curve under it.
        for (int r = 0; r < plots->rowCount(); ++r)
            for (int lane = 0; lane < 2; ++lane) {
                QCOMPARE(plots->referenceCurves(r, lane), static_cast<int>(plots->rows()[r].signalIds.size()));
                QVERIFY(plots->referencePoints(r, lane) > 0);
            }

        std::ifstream in(csv.toStdString());
        std::string error;
        const auto table = core::readCsv(in, error, {"controller"});
        QVERIFY2(table, error.c_str());
        const char* names[2] = {"HRSMC", "HRFSMC"};
        for (int lane = 0; lane < 2; ++lane) {
            const LaneTrace tr = laneFromCsv(*table, names[lane], 4);
            QCOMPARE(tr.t.size(), std::size_t{1501});
            // The reference's x1 spans the run's x1 (kept as floats: to float precision).
            const ui::ReferenceTrace& ref = plots->reference(lane);
            QCOMPARE(ref.endTime(), tr.t.back());
            double lo = 0.0, hi = 0.0;
            QVERIFY(ref.range(ref.signalIndex("x1"), 0.0, 2.0, lo, hi));
            const auto [mn, mx] = std::minmax_element(tr.x[0].begin(), tr.x[0].end());
            QVERIFY2(
                std::abs(lo - *mn) <= 1e-6 * std::abs(*mn) && std::abs(hi - *mx) <= 1e-6 * std::abs(*mx),
                qPrintable(QStringLiteral("x1 in [%1, %2], the run's [%3, %4]").arg(lo).arg(hi).arg(*mn).arg(*mx)));
            // Bounded: at most 2·4096 bucket points and 2·4096 + 3 column points per signal.
            QVERIFY(ref.pointCount() <= ref.catalog().size() * (4 * 4096 + 3));

            // The measures beside the live ones: the finished run's, over the whole run.
            const auto& m = w->metrics()->reference(lane);
            QVERIFY(m.has_value());
            const double duration = tr.t.back() - tr.t.front();
            QVERIFY2(close(m->peakAbsU, peakAbs(tr.u)), names[lane]);
            QVERIFY2(close(m->integralU2, heldIntegral(tr, tr.u, true)), names[lane]);
            double variation = 0.0;
            for (std::size_t k = 1; k < tr.u.size(); ++k) variation += std::abs(tr.u[k] - tr.u[k - 1]);
            QVERIFY2(close(m->chatteringIndex, variation / duration), names[lane]);
            QVERIFY2(close(m->iae[0], heldIntegral(tr, tr.x[0], false)), names[lane]);
            QVERIFY2(close(m->iae[2], heldIntegral(tr, tr.x[2], false)), names[lane]);
            QVERIFY2(close(m->settlingTimeAll(), settlingAll(tr)), qPrintable(QStringLiteral("%1: settling %2 vs %3")
                                                                                  .arg(names[lane])
                                                                                  .arg(m->settlingTimeAll())
                                                                                  .arg(settlingAll(tr))));
        }
        // The table shows them under the live ones, labelled as a whole run.
        ui::MetricsTable* table2 = w->metrics();
        table2->refresh();
        QVERIFY(table2->horizontalHeaderItem(0)->text().contains(QStringLiteral("ref: whole run")));
        const int ref = ui::MetricsTable::kReferenceRole;
        QCOMPARE(table2->item(1, 0)->data(ref).toString(),
                 QStringLiteral("ref ") + QString::number(w->metrics()->reference(0)->peakAbsU, 'f', 3));
        QCOMPARE(table2->item(1, 1)->data(ref).toString(),
                 QStringLiteral("ref ") + QString::number(w->metrics()->reference(1)->peakAbsU, 'f', 3));

        // A zoom, the whole-run window and the overlay keep it; a new run draws over it.
        QwtPlot* p = plots->plot(0, 0);
        p->setAxisScale(QwtAxis::XBottom, 0.1, 0.4);  // what the zoomer does: set the scales, replot
        p->replot();
        QTRY_VERIFY(!plots->followingRun());
        QCOMPARE(plots->referenceCurves(0, 0), 1);
        w->action(QStringLiteral("actionOverlay"))->setChecked(true);
        plots->refresh();
        QCOMPARE(plots->referenceCurves(0, 1), 1);
        QCOMPARE(plots->referenceCurves(0, 0), 1);
        w->action(QStringLiteral("actionOverlay"))->setChecked(false);
        plots->setWindow(0.0);
        plots->refresh();
        QCOMPARE(plots->referenceCurves(1, 0), 1);

        // A second reset with nothing run keeps it; Clear removes it from the plots and the table.
        w->action(QStringLiteral("actionReset"))->trigger();
        QVERIFY(plots->hasReference());
        w->action(QStringLiteral("actionClearReference"))->trigger();
        QVERIFY(!plots->hasReference());
        for (int r = 0; r < plots->rowCount(); ++r) QCOMPARE(plots->referenceCurves(r, 0), 0);
        QVERIFY(!w->metrics()->hasReference());
        QVERIFY(w->metrics()->item(1, 0)->data(ui::MetricsTable::kReferenceRole).toString().isEmpty());
        QVERIFY(!w->metrics()->horizontalHeaderItem(0)->text().contains(QStringLiteral("ref:")));
    }

    void keepKeyAndPlantSwitch()
    {
        auto w = makeWindow(shortPendubot(0.5));
        QVERIFY(w);
        runToEnd(*w);
        if (QTest::currentTestFailed()) return;
        // G and Shift+G are no other action's keys.
        int g = 0, shiftG = 0;
        for (const QAction* a : w->findChildren<QAction*>())
            for (const QKeySequence& k : a->shortcuts()) {
                g += k == QKeySequence(Qt::Key_G);
                shiftG += k == QKeySequence(Qt::SHIFT | Qt::Key_G);
            }
        QCOMPARE(g, 1);
        QCOMPARE(shiftG, 1);
        // G: the run so far becomes the reference, the live run is not cleared.
        QTest::keyClick(w.get(), Qt::Key_G);
        QVERIFY(w->plots()->hasReference());
        QCOMPARE(w->plots()->buffer(0).totalAdded(), std::size_t{501});
        // A preset of the same plant keeps it (its run is what a reference compares with)...
        QVERIFY(w->openPresetFile(QStringLiteral(":/presets/pendubot-paper-k1-5.json")));
        QVERIFY(w->plots()->hasReference());
        QCOMPARE(w->plots()->referenceCurves(0, 0), 1);
        // ...another plant drops it, from the plots and the table.
        w->switchPlant(QStringLiteral("cart-double-pendulum"));
        QCOMPARE(w->bridge()->scenario().plant, std::string("cart-double-pendulum"));
        QVERIFY(!w->plots()->hasReference());
        QVERIFY(!w->metrics()->hasReference());
        for (int r = 0; r < w->plots()->rowCount(); ++r) QCOMPARE(w->plots()->referenceCurves(r, 0), 0);
        // With the automatic keep off, a reset after a run keeps nothing.
        runToEnd(*w);
        if (QTest::currentTestFailed()) return;
        w->action(QStringLiteral("actionAutoReference"))->setChecked(false);
        w->action(QStringLiteral("actionReset"))->trigger();
        QVERIFY(!w->plots()->hasReference());
    }

    void chosenSignalsSurviveSaveAndLoad()
    {
        auto w = makeWindow(core::Scenario::paper("pendubot"));
        QVERIFY(w);
        ui::PlotPanel* plots = w->plots();
        const int uRow = 2;  // x1, x3, then u
        QCOMPARE(plots->rows()[uRow].signalIds, std::vector<std::string>{"u"});
        QVERIFY(plots->chosenRows().empty());
        // In the u plot's menu: tick u_eq, then add a row with eta(S_n) below it.
        QMenu* menu = w->plotMenu(plots->plot(uRow, 0));
        QAction* ueq = menu->findChild<QAction*>(QStringLiteral("signal_u_eq"));
        QVERIFY(ueq);
        ueq->trigger();
        delete menu;
        QTRY_COMPARE(plots->rows()[uRow].signalIds, (std::vector<std::string>{"u", "u_eq"}));
        {
            // In one lane's colour, the two curves are told apart by their pens.
            QList<QPen> pens;
            for (QwtPlotItem* item : plots->plot(uRow, 0)->itemList(QwtPlotItem::Rtti_PlotCurve)) {
                const auto* c = static_cast<QwtPlotCurve*>(item);
                if (c->z() >= 20) pens << c->pen();  // the live curves (a reference is under them)
            }
            QCOMPARE(pens.size(), 2);
            QVERIFY(pens[0].color() != pens[1].color() && pens[0].style() != pens[1].style());
        }
        // An undoable edit like any other.
        w->tuning()->history()->undo->trigger();
        QCOMPARE(plots->rows()[uRow].signalIds, std::vector<std::string>{"u"});
        QVERIFY(!w->document()->isModified());
        w->tuning()->history()->redo->trigger();
        QCOMPARE(plots->rows()[uRow].signalIds, (std::vector<std::string>{"u", "u_eq"}));
        menu = w->plotMenu(plots->plot(uRow, 1));
        menu->findChild<QAction*>(QStringLiteral("addRow_eta"))->trigger();
        delete menu;
        QTRY_COMPARE(plots->rowCount(), 5);
        QCOMPARE(plots->rows()[uRow + 1].signalIds, std::vector<std::string>{"eta"});
        QVERIFY(w->document()->isModified());  // a choice of signals is an edit of the preset

        const QString path = dir_.filePath(QStringLiteral("signals.json"));
        QVERIFY(w->savePresetAs(path));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonArray rows = QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("plots")).toArray();
        QCOMPARE(rows.size(), 5);
        QCOMPARE(rows.at(uRow).toArray(), (QJsonArray{QStringLiteral("u"), QStringLiteral("u_eq")}));

        // Another plant, then the file: its rows come back, not the defaults.
        w->switchPlant(QStringLiteral("cart-double-pendulum"));
        QVERIFY(plots->chosenRows().empty());
        QVERIFY(w->openPresetFile(path));
        QCOMPARE(plots->rowCount(), 5);
        QCOMPARE(plots->rows()[uRow].signalIds, (std::vector<std::string>{"u", "u_eq"}));
        QCOMPARE(plots->rows()[uRow + 1].signalIds, std::vector<std::string>{"eta"});
        QVERIFY(!w->document()->isModified());

        // A file without "plots" (every built-in one) opens on the plant's default rows.
        QVERIFY(w->openPresetFile(QStringLiteral(":/presets/pendubot-paper-k1-5.json")));
        QVERIFY(plots->chosenRows().empty());
        QCOMPARE(plots->rowCount(), static_cast<int>(ui::defaultPlotRows(*plots->plant()).size()));
    }

    void unknownSignalIsRefusedByName()
    {
        const QByteArray good = io::presetToJson(
            io::PresetDocument{core::Scenario::paper("pendubot"), {}, {}, {{"x1"}, {"u", "u_switch"}}});
        const io::PresetResult ok = io::presetFromJson(good);
        QVERIFY2(ok.ok(), qPrintable(ok.error));
        QCOMPARE(ok.plots, (std::vector<std::vector<std::string>>{{"x1"}, {"u", "u_switch"}}));

        QByteArray bad = good;
        bad.replace("\"u_switch\"", "\"u_wobble\"");
        const io::PresetResult r = io::presetFromJson(bad);
        QVERIFY(!r.ok());
        QVERIFY2(r.error.contains(QStringLiteral("plots[1][1]")) && r.error.contains(QStringLiteral("u_wobble")),
                 qPrintable(r.error));
        // The cart's x5 is no signal of the Pendubot's.
        QByteArray x5 = good;
        x5.replace("[\"x1\"]", "[\"x5\"]");
        QVERIFY(io::presetFromJson(x5).error.contains(QStringLiteral("unknown signal \"x5\"")));

        // The lab refuses the file the same way and changes nothing.
        auto w = makeWindow(core::Scenario::paper("pendubot"));
        QVERIFY(w);
        const QString path = dir_.filePath(QStringLiteral("bad.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(bad);
        f.close();
        const int rowsBefore = w->plots()->rowCount();
        QVERIFY(!w->openPresetFile(path));
        QCOMPARE(warnings_.size(), 1);
        QVERIFY2(warnings_[0].contains(QStringLiteral("u_wobble")), qPrintable(warnings_[0]));
        QCOMPARE(w->plots()->rowCount(), rowsBefore);
    }

    // Not a check: with HSMC_SCREENSHOT=file.png, the lab at 1366×768 with a reference run (the
    // paper's gains) under a run with a larger k and a smaller c1, for people to look at.
    void screenshot()
    {
        const QString path = qEnvironmentVariable("HSMC_SCREENSHOT");
        if (path.isEmpty()) QSKIP("HSMC_SCREENSHOT is not set");
        auto w = makeWindow(shortPendubot(3.0));
        QVERIFY(w);
        runToEnd(*w);
        if (QTest::currentTestFailed()) return;
        w->action(QStringLiteral("actionReset"))->trigger();
        test::typeInto(w->parameters()->control(QStringLiteral("k"))->spinBox(), QStringLiteral("12"));
        test::typeInto(w->parameters()->control(QStringLiteral("c1"))->spinBox(), QStringLiteral("4.5"));
        runToEnd(*w);
        if (QTest::currentTestFailed()) return;
        // The whole run on the time axis (the toolbar's "whole run"), the keyboard off the fields.
        auto* window = w->findChild<QComboBox*>(QStringLiteral("windowBox"));
        window->setCurrentIndex(window->findData(0.0));
        w->setFocus();
        QTest::qWait(300);
        w->metrics()->refresh();
        w->plots()->refresh();
        QVERIFY(w->grab().save(path));
    }
};

QTEST_MAIN(TestReference)
#include "tst_reference.moc"
