// SPDX-License-Identifier: MIT
// The lab's live metrics measure "since the last edit or reset": fed with the paper's Pendubot
// as the simulator runs it, the table's measures after an edit at t_e are checked against what
// core's whole-run accumulator says of the same trace and against sums over the trace's tail done
// here by hand — the settling time counts from t_e, peak |u| ignores the start's transient, IAE
// covers [t_e, end) only — whether the edit is reported before or after the samples that follow
// it. The header names the span, each row's tooltip its definition.
#include "MetricsTable.h"

#include "metrics/MetricsAccumulator.h"
#include "sim/Scenario.h"

#include <QHeaderView>
#include <QtTest>
#include "Near.h"

#include <cmath>

using namespace hsmc;
using hsmc::ui::MetricsTable;

namespace {

using Trace = std::vector<std::array<core::Sample, 2>>;

const Trace& paperRun()
{
    static const Trace trace = [] {
        const core::Scenario s = core::Scenario::paper("pendubot");
        core::Simulator sim = core::makeSimulator(s);
        Trace out;
        sim.run(6.0, [&](std::uint64_t, std::span<const core::Sample> rows) { out.push_back({rows[0], rows[1]}); });
        return out;
    }();
    return trace;
}

core::Event edit(std::uint32_t lanes, const std::string& name, const std::string& value)
{
    core::Event e;
    e.kind = core::EventKind::Edit;
    e.lanes = lanes;
    e.changes = {{name, value}};
    return e;
}

// Feeds the trace's rows with from <= t < to.
void feed(MetricsTable& table, double from, double to)
{
    for (const auto& row : paperRun())
        if (row[0].t >= from - 1e-12 && row[0].t < to - 1e-12)
            for (int lane = 0; lane < 2; ++lane) table.add(lane, row[lane]);
}

void setUp(MetricsTable& table)
{
    const core::Scenario s = core::Scenario::paper("pendubot");
    table.setPlant(core::makePlant("pendubot"), s.sim.ts);
    table.setScenario(s);
}

}  // namespace

class TestLiveMetrics : public QObject {
    Q_OBJECT

private slots:
    void afterAnEditTheMeasuresStartAtIt_data()
    {
        QTest::addColumn<double>("reportedAt");  // when the edit's report reaches the table (trace time)
        QTest::newRow("reported before its samples") << 2.9;
        QTest::newRow("reported with them") << 3.0;
        QTest::newRow("reported 0.5 s late") << 3.5;
    }
    void afterAnEditTheMeasuresStartAtIt()
    {
        QFETCH(double, reportedAt);
        constexpr double tEdit = 3.0;
        const Trace& trace = paperRun();
        // The whole run as core measures it (the CLI's and the report's numbers).
        core::MetricsAccumulator whole(4, 1e-3);
        for (const auto& row : trace) whole.add(row[0]);
        const core::Metrics w = whole.result();
        // The paper's case settles well before 3 s: the edit finds it settled.
        QVERIFY2(std::isfinite(w.settlingTimeAll()) && w.settlingTimeAll() < tEdit,
                 qPrintable(QString::number(w.settlingTimeAll())));
        // By hand, over the tail [t_e, 6 s]: peak |u|, ∫|x1| dt (rectangles of the ZOH rows).
        double peakTail = 0.0, iaeTail = 0.0;
        for (std::size_t k = 0; k < trace.size(); ++k) {
            const core::Sample& s = trace[k][0];
            if (s.t < tEdit - 1e-9) continue;
            peakTail = std::max(peakTail, std::abs(s.control.u));
            if (k + 1 < trace.size()) iaeTail += std::abs(s.x[0]) * (trace[k + 1][0].t - s.t);
        }

        MetricsTable table;
        setUp(table);
        QCOMPARE(table.spanText(0), QStringLiteral("since reset"));
        feed(table, 0.0, reportedAt);
        // An edit that does not disturb the plant (the value it already has), at t_e = 3 s.
        table.edited(tEdit, edit(3, "k", "3.687"));
        feed(table, reportedAt, 10.0);
        const core::Metrics m = table.metrics(0);
        HSMC_COMPARE_NEAR(m.duration, 3.0, 1e-9);
        // Settled before the edit and not disturbed: settled from t_e on (0 s), not t_e + …
        QCOMPARE(m.settlingTimeAll(), 0.0);
        // The start's transient is not in the span: its |u| (≈ 2 N·m) is about three times the
        // chattering tail's.
        HSMC_COMPARE_NEAR(m.peakAbsU, peakTail, 1e-12);
        QVERIFY2(m.peakAbsU < 0.5 * w.peakAbsU,
                 qPrintable(QStringLiteral("live %1, whole run %2").arg(m.peakAbsU).arg(w.peakAbsU)));
        HSMC_COMPARE_NEAR(m.iae[0], iaeTail, 1e-12);
        QVERIFY(m.iae[0] < w.iae[0]);
        // The header names the span.
        QCOMPARE(table.spanText(0), QStringLiteral("since t = 3.0 s (last edit: k)"));
        QCOMPARE(table.horizontalHeaderItem(0)->text(), QStringLiteral("HRSMC\nsince t = 3.0 s\nlast edit: k"));
        QVERIFY(table.horizontalHeaderItem(0)->toolTip().contains(QStringLiteral("since t = 3.0 s (last edit: k)")));
        QVERIFY(table.horizontalHeaderItem(0)->text().startsWith(QStringLiteral("HRSMC")));

        // An edit of many names (the Ideal / Realistic switch sets ten) is named by its first and
        // how many more, so the narrow column's header is not cut; two are both named.
        core::Event many = edit(3, "k", "4");
        many.changes.push_back({"eta", "2"});
        table.edited(4.0, many);
        QCOMPARE(table.spanText(0), QStringLiteral("since t = 4.0 s (last edit: k, η)"));
        many.changes.push_back({"c1", "5"});
        table.edited(5.0, many);
        QCOMPARE(table.spanText(0), QStringLiteral("since t = 5.0 s (last edit: k +2)"));
    }

    void aDisturbingEditSettlesFromTheEdit()
    {
        // The same trace, the edit at 0.0 s + a little: the start's transient is in the span, so the
        // span's settling time is the whole run's minus the edit time (both from core's accumulator
        // and its band of 2 % of the start's peak).
        const Trace& trace = paperRun();
        core::MetricsAccumulator whole(4, 1e-3);
        for (const auto& row : trace) whole.add(row[0]);
        const double ts = whole.result().settlingTimeAll();
        QVERIFY(std::isfinite(ts) && ts > 0.2);
        MetricsTable table;
        setUp(table);
        feed(table, 0.0, 0.1);
        table.edited(0.1, edit(1, "eta", "1.5"));
        feed(table, 0.1, 10.0);
        HSMC_COMPARE_NEAR(table.metrics(0).settlingTimeAll(), ts - 0.1, 1e-9);
    }

    void onlyTheLanesAnEditChangesStartAgain()
    {
        MetricsTable table;
        setUp(table);
        feed(table, 0.0, 2.0);
        table.edited(1.5, edit(1, "k", "4"));  // HRSMC only
        QVERIFY(table.spanText(0).contains(QStringLiteral("last edit: k")));
        QCOMPARE(table.spanText(1), QStringLiteral("since reset"));
        QCOMPARE(table.spanStart(1), 0.0);
        table.edited(1.8, edit(3, "k1", "2"));  // both lanes' parameters, but only HRFSMC reads k1
        QCOMPARE(table.spanStart(0), 1.5);
        QCOMPARE(table.spanText(1), QStringLiteral("since t = 1.8 s (last edit: k₁)"));
        table.edited(1.9, edit(0, "amplitude", "0.05"));  // the disturbance: both lanes
        QCOMPARE(table.spanStart(0), 1.9);
        QCOMPARE(table.spanStart(1), 1.9);
        table.clear();
        QCOMPARE(table.spanText(0), QStringLiteral("since reset"));
        QCOMPARE(table.spanText(1), QStringLiteral("since reset"));
    }

    void notSettledAndTheDefinitions()
    {
        MetricsTable table;
        setUp(table);
        feed(table, 0.0, 0.3);  // still in the transient
        table.refresh();
        QCOMPARE(table.item(0, 0)->text(), QStringLiteral("not settled"));
        QCOMPARE(table.item(0, 1)->text(), QStringLiteral("not settled"));
        for (int r = 0; r < table.rowCount(); ++r) {
            const QString tip = table.verticalHeaderItem(r)->toolTip();
            QVERIFY2(tip.contains(QStringLiteral("span")), qPrintable(tip));
            QVERIFY2(tip.contains(QStringLiteral("since the last edit")), qPrintable(tip));
            QVERIFY2(tip.contains(QLatin1Char('(')), qPrintable(tip));  // its unit
        }
        QVERIFY(table.verticalHeaderItem(0)->toolTip().contains(QStringLiteral("2 %")));
        QVERIFY(table.verticalHeaderItem(1)->toolTip().contains(QStringLiteral("N·m")));
    }
};

QTEST_MAIN(TestLiveMetrics)
#include "tst_livemetrics.moc"
