// SPDX-License-Identifier: MIT
// PlotPanel on the offscreen platform: rows are lists of signal ids, so a row can show any signal
// of the plant's catalogue (u's parts, eta, d_i) with no change to the panel; the columns are
// named and coloured by the lanes' controllers (core's ControllerKind).
#include "PlotPanel.h"

#include "widgets/Palette.h"

#include "control/ControllerKind.h"
#include "sim/Scenario.h"

#include <QLabel>
#include <QPen>
#include <QtTest>

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>

using namespace hsmc;
using hsmc::ui::PlotPanel;
using hsmc::ui::PlotRow;

class TestPlotPanel : public QObject {
    Q_OBJECT

    // One second of the paper's Pendubot, side by side.
    static std::vector<std::array<core::Sample, 2>> run()
    {
        core::Scenario s = core::Scenario::paper("pendubot");
        core::Simulator sim = core::makeSimulator(s);
        std::vector<std::array<core::Sample, 2>> out;
        sim.run(1.0, [&](std::uint64_t, std::span<const core::Sample> rows) { out.push_back({rows[0], rows[1]}); });
        return out;
    }

private slots:
    void aRowShowsWhateverSignalsItNames()
    {
        PlotPanel panel;
        panel.setPlant(core::makePlant("pendubot"), 1e-3);
        panel.resize(900, 600);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        panel.setRows({PlotRow{{"u_eq", "u_reach", "u_switch", "u_mismatch"}, QStringLiteral("parts of u"), {}},
                       PlotRow{{"eta"}, QStringLiteral("η"), {}},
                       PlotRow{{"d1", "no-such-signal", "d2"}, QStringLiteral("d"), {}}});
        QCOMPARE(panel.rowCount(), 3);
        QCOMPARE(panel.positionRows(), 0);
        QCOMPARE(panel.plot(0, 0)->itemList(QwtPlotItem::Rtti_PlotCurve).size(), 4);
        QCOMPARE(panel.plot(2, 0)->itemList(QwtPlotItem::Rtti_PlotCurve).size(), 2);  // the unknown id is left out
        const auto samples = run();
        for (const auto& pair : samples)
            for (int lane = 0; lane < 2; ++lane) panel.append(lane, pair[lane]);
        QVERIFY(panel.refresh());
        QCOMPARE(panel.curvePoints(1, 0), samples.size());
        // The eta row's y-range covers HRFSMC's fuzzy eta of the run.
        double lo = 1e300, hi = -1e300;
        for (const auto& pair : samples) {
            lo = std::min(lo, pair[1].control.eta);
            hi = std::max(hi, pair[1].control.eta);
        }
        QVERIFY(hi > lo);  // eta(S_n) varies along the run
        const QwtInterval y = panel.plot(1, 1)->axisInterval(QwtAxis::YLeft);
        QVERIFY(y.minValue() <= lo && y.maxValue() >= hi);
        // Back to the default rows: the data was kept.
        panel.setPlant(core::makePlant("pendubot"), 1e-3);
        QCOMPARE(panel.rowCount(), 4);
    }

    void theColumnsAreTheLanes()
    {
        PlotPanel panel;
        panel.setPlant(core::makePlant("pendubot"), 1e-3);
        const core::ControllerKind& a = core::controllerKind("hrfsmc");
        const core::ControllerKind& b = core::controllerKind("hrsmc");
        panel.setLanes(a, b);  // swapped: the panel follows, nothing is fixed to a column
        QCOMPARE(panel.laneName(0), QStringLiteral("HRFSMC"));
        QCOMPARE(panel.laneColour(0), QColor(0xff, 0x7f, 0x0e));
        QCOMPARE(panel.laneColour(1), QColor(0x1f, 0x77, 0xb4));
        const auto curves = panel.plot(0, 0)->itemList(QwtPlotItem::Rtti_PlotCurve);
        QCOMPARE(static_cast<QwtPlotCurve*>(curves.front())->pen().color(), QColor(0xff, 0x7f, 0x0e));
        QVERIFY(panel.plotName(panel.plot(0, 1)).endsWith(QStringLiteral("(HRSMC)")));
        bool header = false;
        for (QLabel* l : panel.findChildren<QLabel*>())
            header = header || l->text().startsWith(QStringLiteral("HRFSMC ·"));
        QVERIFY(header);
    }
};

QTEST_MAIN(TestPlotPanel)
#include "tst_plotpanel.moc"
