// SPDX-License-Identifier: MIT
// Kicking the plant in the lab (ui/lab/KickControl, widgets/KickDrag): the Kick action puts one kick
// in the run's event log, both lanes receive it at the same sample — their traces leave the
// un-kicked run's at that sample's next row and not before — it is marked in both columns, and the
// exported CSV's preset replays it bit for bit. Ctrl+drag picks the link and the sign by hand.
#include "KickControl.h"
#include "LabWindow.h"
#include "PlotPanel.h"

#include "batch/RunAndMeasure.h"
#include "io/CsvWriter.h"
#include "io/Preset.h"
#include "io/TraceExport.h"
#include "plants/Plant.h"
#include "widgets/KickDrag.h"
#include "widgets/PlantView.h"

#include <QAction>
#include <QTemporaryDir>
#include <QtTest>

#include <sstream>

using namespace hsmc;
using hsmc::ui::LabWindow;

namespace {

// The text rows of a CSV (no comments, no header).
QList<QByteArray> dataRows(const QByteArray& text)
{
    QList<QByteArray> rows;
    for (const QByteArray& line : text.split('\n'))
        if (!line.isEmpty() && !line.startsWith('#')) rows << line;
    if (!rows.isEmpty()) rows.removeFirst();
    return rows;
}

// Both lanes of s run by core, in the lab's CSV row format (lane 0, lane 1 per sample).
QList<QByteArray> replay(core::Scenario s, const core::EventLog* events, qsizetype rows)
{
    s.duration = s.sim.ts * static_cast<double>(rows / 2 - 1);
    std::ostringstream out;
    core::CsvWriter writer(out, core::makePlant(s.plant)->subsystems(), {"controller"});
    const std::string names[2] = {"HRSMC", "HRFSMC"};
    core::RunOptions options;
    options.events = events;
    options.sink = [&](std::uint64_t, std::span<const core::Sample> lanes) {
        for (std::size_t i = 0; i < lanes.size(); ++i) writer.writeRow(lanes[i], std::span(&names[i], 1));
    };
    if (!core::runAndMeasure(s, options).finished()) return {};
    return QByteArray::fromStdString(out.str()).split('\n');  // rows only: no header was written
}

}  // namespace

class TestLabKick : public QObject {
    Q_OBJECT
private slots:
    void kickActionHitsBothLanesAtOneSample();
    void ctrlDragPicksTheLinkAndTheSign();
};

void TestLabKick::kickActionHitsBothLanesAtOneSample()
{
    const core::Scenario s = core::Scenario::paper("pendubot");
    LabWindow w(s);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setRate(0.0);  // as fast as possible: nothing is dropped
    w.run();
    QTRY_VERIFY_WITH_TIMEOUT(w.plots()->curvePoints(0, 0) >= 200, 15000);
    QTest::keyClick(&w, Qt::Key_K);  // the Kick action's shortcut: the Pendubot's joint 2, 0.1 N·m, 50 ms
    QTRY_VERIFY_WITH_TIMEOUT(!w.recorder().events().empty(), 5000);
    const double kickedAt = w.bridge()->status().simTime;
    QTRY_VERIFY_WITH_TIMEOUT(w.bridge()->status().simTime > kickedAt + 0.3, 15000);
    w.pause();
    QTRY_VERIFY(!w.bridge()->status().running);
    QTest::qWait(100);  // the last frame drained into the recording
    QCOMPARE(w.bridge()->status().dropped, std::uint64_t{0});

    // One event in the log: the kick as set, stamped with the sample both lanes got it at.
    QCOMPARE(w.recorder().events().size(), std::size_t{1});
    const core::Event kick = w.recorder().events().events().front();
    QVERIFY(kick.kind == core::EventKind::Kick);
    QCOMPARE(kick.joint, 1);
    QCOMPARE(kick.size, 0.1);
    QCOMPARE(kick.duration, 0.05);
    QVERIFY(kick.sample > 0);
    // Marked in both columns, as a kick (the whole run in view: as fast as possible, the kick may
    // already have scrolled out of the last 10 s).
    w.plots()->setWindow(0.0);
    QCOMPARE(w.plots()->markCount(0), 1);
    QCOMPARE(w.plots()->markCount(1), 1);
    for (int column = 0; column < 2; ++column) {
        QTRY_VERIFY(!w.plots()->markViews(column).empty());  // laid out at the next frame's replot
        const auto views = w.plots()->markViews(column);
        QVERIFY2(views.front().toolTip.contains(QStringLiteral("joint 2")), qPrintable(views.front().toolTip));
    }

    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("run.csv"));
    QVERIFY(w.exportRunCsv(csv));
    const io::PresetResult preset = io::presetFromCsvComments(csv);
    QVERIFY2(preset.ok(), qPrintable(preset.error));
    QVERIFY(preset.events == w.recorder().events());  // saved with the CSV
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> rows = dataRows(f.readAll());
    QVERIFY(rows.size() > 2 * static_cast<qsizetype>(kick.sample + 300));

    // Against core's run without the kick: every row up to sample k is the same, and both lanes
    // leave it at row k + 1 — the first state after the push — together.
    const QList<QByteArray> plain = replay(*preset.scenario, nullptr, rows.size());
    QVERIFY(plain.size() >= rows.size());
    const auto k = static_cast<qsizetype>(kick.sample);
    for (qsizetype i = 0; i < 2 * (k + 1); ++i) QVERIFY2(rows[i] == plain[i], qPrintable(QString::number(i)));
    QVERIFY(rows[2 * (k + 1)] != plain[2 * (k + 1)]);          // lane 0 (HRSMC)
    QVERIFY(rows[2 * (k + 1) + 1] != plain[2 * (k + 1) + 1]);  // lane 1 (HRFSMC)
    // And the exported preset with its event replays the lab's run bit for bit.
    const QList<QByteArray> again = replay(*preset.scenario, &preset.events, rows.size());
    for (qsizetype i = 0; i < rows.size(); ++i) QVERIFY2(rows[i] == again.value(i), qPrintable(QString::number(i)));
}

void TestLabKick::ctrlDragPicksTheLinkAndTheSign()
{
    // The Pendubot upright (x = 0): link 1 from the pivot (0, 0) straight up to the elbow, link 2
    // above it. A drag to the left at link 2's middle pushes joint 2 counter-clockwise, which
    // increases q2 (positive angles turn counter-clockwise); a drag at link 1 turns joint 1.
    const auto plant = core::makePlant("pendubot");
    const core::PlantPose pose = plant->pose(core::State{});
    const core::Point2 elbow = pose.chain[1], tip = pose.chain[2];
    const core::Point2 mid2{(elbow.x + tip.x) / 2, (elbow.y + tip.y) / 2};
    const double quarter = 0.25 * plant->reach();
    auto pick = ui::pickKick(*plant, {}, mid2, {mid2.x - quarter, mid2.y});
    QVERIFY(pick);
    QCOMPARE(pick->joint, 1);
    QVERIFY(std::abs(pick->size - ui::referenceKick(*plant, 1)) < 1e-9 * ui::referenceKick(*plant, 1));
    const core::Point2 mid1{elbow.x / 2, elbow.y / 2};
    pick = ui::pickKick(*plant, {}, mid1, {mid1.x + 0.5 * quarter, mid1.y});
    QVERIFY(pick);
    QCOMPARE(pick->joint, 0);
    QVERIFY(std::abs(pick->size + 0.5 * ui::referenceKick(*plant, 0)) < 1e-9);
    // A click without a drag asks for nothing.
    QVERIFY(!ui::pickKick(*plant, {}, mid1, mid1));

    // On the window: Ctrl+drag on the HRSMC animation kicks both lanes (one event in the log).
    LabWindow w(core::Scenario::paper("pendubot"));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* view = w.findChild<ui::PlantView*>(QStringLiteral("viewHrsmc"));
    QVERIFY(view);
    w.run();
    QTRY_VERIFY_WITH_TIMEOUT(w.plots()->curvePoints(0, 0) >= 50, 15000);
    const core::PlantPose now = plant->pose(view->state());
    const QPointF from = view->toWidget({(now.chain[1].x + now.chain[2].x) / 2, (now.chain[1].y + now.chain[2].y) / 2});
    const QPointF to = from + QPointF(-0.25 * plant->reach() * view->pixelsPerMetre(), 0.0);
    QTest::mousePress(view, Qt::LeftButton, Qt::ControlModifier, from.toPoint());
    QTest::mouseMove(view, to.toPoint());
    QTest::mouseRelease(view, Qt::LeftButton, Qt::ControlModifier, to.toPoint());
    QTRY_COMPARE_WITH_TIMEOUT(w.recorder().events().size(), std::size_t{1}, 5000);
    const core::Event e = w.recorder().events().events().front();
    QVERIFY(e.kind == core::EventKind::Kick);
    QCOMPARE(e.joint, 1);
    QVERIFY(e.size > 0.0);
    QCOMPARE(e.duration, 0.05);
}

QTEST_MAIN(TestLabKick)
#include "tst_labkick.moc"
