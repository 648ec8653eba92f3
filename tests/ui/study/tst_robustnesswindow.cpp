// SPDX-License-Identifier: MIT
// The lab's Robustness window on the offscreen platform, with the lab beside it: a small grid
// runs to the end and every cell of every map gets a value; Cancel stops a large study early
// while the GUI's event loop keeps turning; a click on a map cell loads exactly that cell's
// scenario into the lab as one undoable step; the exported table has one row per cell with the
// grid's axis values (worked out by hand from from/to/points).
#include "DistributionsView.h"
#include "EditHistory.h"
#include "LabTuning.h"
#include "LabWindow.h"
#include "RobustnessMaps.h"
#include "RobustnessWindow.h"
#include "StudyForm.h"
#include "StudyJob.h"
#include "StudySummaryPanel.h"

#include "control/ControllerParams.h"
#include "io/Csv.h"
#include "io/Preset.h"
#include "io/StudyFile.h"
#include "study/StudyMapPlot.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QToolTip>
#include <QUndoStack>
#include <QtTest>

#include <qwt_plot_canvas.h>
#include <qwt_plot_histogram.h>

#include <cmath>

#include <set>

using namespace hsmc;
using hsmc::ui::LabWindow;
using hsmc::ui::RobustnessWindow;

namespace {
constexpr int kStudyTimeoutMs = 240000;  // a generous bound on a slow, shared machine; not a timing test

/// A 3 × 3 grid over c1 ∈ {5, 6, 7} and k ∈ {2, 3, 4} on a short Pendubot run.
core::StudySpec smallGrid(const core::Scenario& base)
{
    core::StudySpec s;
    s.name = "test-grid";
    s.base = base;
    s.base.duration = 0.5;
    s.form = core::StudyForm::Grid;
    s.axes = {{"c1", 5.0, 7.0, 3, core::Spacing::Linear}, {"k", 2.0, 4.0, 3, core::Spacing::Linear}};
    s.seed = 7;
    return s;
}

RobustnessWindow* openWindow(LabWindow& lab)
{
    lab.action(QStringLiteral("actionRobustness"))->trigger();
    return lab.findChild<RobustnessWindow*>(QStringLiteral("robustnessWindow"));
}

bool runToEnd(RobustnessWindow* w)
{
    QSignalSpy done(w, &RobustnessWindow::studyFinished);
    QTest::mouseClick(w->runButton(), Qt::LeftButton);
    return done.wait(kStudyTimeoutMs) && done.count() == 1 && !done.at(0).at(0).toBool();
}

/// A point of the canvas of map that lies in cell index (searched on a coarse pixel raster).
std::optional<QPoint> pointOf(const ui::StudyMapPlot* map, std::size_t index)
{
    const QSize size = map->canvas()->size();
    for (int y = 2; y < size.height(); y += 3)
        for (int x = 2; x < size.width(); x += 3)
            if (map->cellAt(QPointF(x, y)) == index) return QPoint(x, y);
    return std::nullopt;
}
}  // namespace

class TestRobustnessWindow : public QObject {
    Q_OBJECT
private slots:
    void opensFromTheMenuWithTheLabsScenario();
    void smallGridRunsToTheEndAndFillsEveryCell();
    void cancelStopsTheStudyWhileTheGuiRuns();
    void clickingACellLoadsItsScenarioIntoTheLab();
    void exportedTableHasOneRowPerCellWithTheGridValues();
    void invalidStudyIsRefusedWithAMessage();
    void monteCarloShowsEveryRunInTheDistributions();
    void savedStudyOpensAgainAndMapsExport();
    void pickersListEveryStudyVariableWithItsRange();
    void hoverShowsTheCellsValues();
    void oneAxisGridIsOneRowOfCells();
    void builtInStudiesOpenFromTheOpenButton();
};

void TestRobustnessWindow::opensFromTheMenuWithTheLabsScenario()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    RobustnessWindow* w = openWindow(lab);
    QVERIFY(w);
    QVERIFY(w->isVisible());
    QVERIFY(w->isWindow());  // non-modal, a window of its own
    QVERIFY(!w->isModal());
    // Its base is the lab's scenario: the spec it would run starts from the same preset.
    QCOMPARE(io::presetToJson(w->form()->spec(lab.bridge()->scenario()).base),
             io::presetToJson(lab.bridge()->scenario()));
    QCOMPARE(openWindow(lab), w);  // the same window again, not a second one
}

void TestRobustnessWindow::smallGridRunsToTheEndAndFillsEveryCell()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    RobustnessWindow* w = openWindow(lab);
    const core::StudySpec spec = smallGrid(lab.bridge()->scenario());
    w->setStudy(spec, core::StudyMetric::SettlingTime);
    QVERIFY(runToEnd(w));
    QCOMPARE(w->results().size(), std::size_t{9});
    std::set<std::size_t> indices;
    for (const core::CellResult& c : w->results()) {
        indices.insert(c.index);
        QCOMPARE(c.lanes.size(), std::size_t{2});
    }
    QCOMPARE(indices.size(), std::size_t{9});
    QCOMPARE(*indices.rbegin(), std::size_t{8});
    for (std::size_t i = 0; i < 9; ++i) QVERIFY2(!w->maps()->cellText(i).isEmpty(), qPrintable(QString::number(i)));
    // Every cell of every map answers a click: each map covers the 3 × 3 grid.
    for (const ui::StudyMapPlot* map : w->maps()->maps())
        for (std::size_t i = 0; i < 9; ++i) QVERIFY2(pointOf(map, i).has_value(), qPrintable(QString::number(i)));
    QCOMPARE(w->progressBar()->value(), 9);
    QVERIFY(w->runButton()->isEnabled());
    QVERIFY(!w->cancelButton()->isEnabled());
}

void TestRobustnessWindow::cancelStopsTheStudyWhileTheGuiRuns()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    lab.run();  // the lab's live simulation runs meanwhile
    RobustnessWindow* w = openWindow(lab);
    core::StudySpec spec = smallGrid(lab.bridge()->scenario());
    spec.base.duration = 5.0;
    spec.axes = {{"c1", 4.5, 7.0, 64, core::Spacing::Linear}, {"k", 1.0, 8.0, 64, core::Spacing::Linear}};
    w->setStudy(spec, core::StudyMetric::SettlingTime);
    int ticks = 0;
    QTimer tick;
    connect(&tick, &QTimer::timeout, this, [&ticks] { ++ticks; });
    tick.start(5);
    QSignalSpy batches(w->job(), &ui::StudyJob::results);
    QSignalSpy done(w, &RobustnessWindow::studyFinished);
    QTest::mouseClick(w->runButton(), Qt::LeftButton);
    QVERIFY(w->isRunning());
    QVERIFY(batches.wait(kStudyTimeoutMs));
    const int ticksAtFirstBatch = ticks;
    QVERIFY(ticksAtFirstBatch > 0);  // the event loop turned while the cells ran
    QTest::mouseClick(w->cancelButton(), Qt::LeftButton);
    QVERIFY(done.wait(kStudyTimeoutMs));
    QVERIFY(done.at(0).at(0).toBool());  // cancelled
    QVERIFY(!w->isRunning());
    QVERIFY(w->results().size() < std::size_t{64 * 64});
    QVERIFY(!w->results().empty());
    // The first cells delivered are the coarse ones: every one of them lies on the stride-2 subgrid.
    const auto first = batches.at(0).at(0).value<std::vector<core::CellResult>>();
    for (const core::CellResult& c : first) {
        QCOMPARE(c.index % 64 % 2, std::size_t{0});
        QCOMPARE(c.index / 64 % 2, std::size_t{0});
    }
    // Cell 0 is the first of every coarse subgrid; cell 1 (an odd column) comes in the last quarter.
    std::set<std::size_t> run;
    for (const core::CellResult& c : w->results()) run.insert(c.index);
    QVERIFY(run.count(0));
    QVERIFY(!run.count(1));
    // The map shows the coarse picture where cells have not run: cell 1 shows cell 0's block,
    // and a click on it still loads cell 1's own scenario.
    ui::StudyMapPlot* map = w->maps()->maps()[0];
    const auto at = pointOf(map, 1);
    QVERIFY(at);
    QVERIFY(w->maps()->cellText(1).isEmpty());  // no tool tip: it has not run
    QTest::mouseClick(map->canvas(), Qt::LeftButton, {}, *at);
    QCOMPARE(io::presetToJson(lab.bridge()->scenario()), io::presetToJson(core::cellScenario(spec, 1).scenario));
}

void TestRobustnessWindow::clickingACellLoadsItsScenarioIntoTheLab()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    RobustnessWindow* w = openWindow(lab);
    const core::StudySpec spec = smallGrid(lab.bridge()->scenario());
    w->setStudy(spec, core::StudyMetric::SettlingTime);
    QVERIFY(runToEnd(w));
    const core::Scenario before = lab.bridge()->scenario();
    QUndoStack* undo = lab.tuning()->history()->stack();
    const int steps = undo->count();

    const std::size_t cell = 5;  // ix = 2, iy = 1: c1 = 7, k = 3
    ui::StudyMapPlot* map = w->maps()->maps()[1];
    const auto at = pointOf(map, cell);
    QVERIFY(at);
    QTest::mouseClick(map->canvas(), Qt::LeftButton, {}, *at);

    const core::CellScenario expected = core::cellScenario(spec, cell);
    QVERIFY(!expected.refused);
    const core::Scenario& got = lab.bridge()->scenario();
    QCOMPARE(got.plant, expected.scenario.plant);
    QCOMPARE(got.plantParams, expected.scenario.plantParams);
    QVERIFY(got.truePlant == expected.scenario.truePlant);
    QCOMPARE(got.duration, expected.scenario.duration);
    QCOMPARE(got.duration, 0.5);
    for (std::size_t j = 0; j < got.x0.size(); ++j) QCOMPARE(got.x0[j], expected.scenario.x0[j]);
    QCOMPARE(got.sim.seed, expected.scenario.sim.seed);
    QCOMPARE(got.sim.ts, expected.scenario.sim.ts);
    QCOMPARE(got.lanes.size(), expected.scenario.lanes.size());
    for (std::size_t l = 0; l < got.lanes.size(); ++l) {
        QCOMPARE(got.lanes[l].controller, expected.scenario.lanes[l].controller);
        for (const std::string& name : core::parameterNames(got.lanes[l].params.n))
            QCOMPARE(core::getParameter(got.lanes[l].params, name),
                     core::getParameter(expected.scenario.lanes[l].params, name));
        // The cell's values, worked out by hand from the grid: c1 = 7, k = 3.
        QCOMPARE(got.lanes[l].params.c[0], 7.0);
        QCOMPARE(got.lanes[l].params.k, 3.0);
    }
    // Everything else too, as the preset the lab would save.
    QCOMPARE(io::presetToJson(got), io::presetToJson(expected.scenario));
    QVERIFY(lab.action(QStringLiteral("actionRun"))->isChecked());  // it runs live

    // One undoable step, like any load: Undo brings back the scenario before the click.
    QCOMPARE(undo->count(), steps + 1);
    undo->undo();
    QCOMPARE(io::presetToJson(lab.bridge()->scenario()), io::presetToJson(before));
}

void TestRobustnessWindow::exportedTableHasOneRowPerCellWithTheGridValues()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    RobustnessWindow* w = openWindow(lab);
    w->setStudy(smallGrid(lab.bridge()->scenario()), core::StudyMetric::Iae);
    QVERIFY(runToEnd(w));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("runs.csv"));
    QVERIFY(w->exportTable(path));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
    QCOMPARE(lines.size(), 1 + 9);
    const QList<QByteArray> header = lines[0].split(',');
    QCOMPARE(header.value(0), QByteArray("index"));
    QCOMPARE(header.value(1), QByteArray("c1"));
    QCOMPARE(header.value(2), QByteArray("k"));
    const QByteArray perLane[] = {"status", "success", "t_end",        "settling_time",
                                  "iae",    "peak_u",  "rms_u_last_s", "chattering"};
    QCOMPARE(header.size(), 3 + 2 * 8);
    for (int l = 0; l < 2; ++l)
        for (int c = 0; c < 8; ++c)
            QCOMPARE(header[3 + l * 8 + c], QByteArray(l == 0 ? "hrsmc." : "hrfsmc.") + perLane[c]);
    // From 5 to 7 in 3 points: 5, 6, 7 (x, fastest); from 2 to 4 in 3 points: 2, 3, 4 (y).
    const double c1[] = {5, 6, 7};
    const double k[] = {2, 3, 4};
    for (int i = 0; i < 9; ++i) {
        const QList<QByteArray> row = lines[1 + i].split(',');
        QCOMPARE(row.size(), header.size());
        QCOMPARE(row[0].toInt(), i);
        QCOMPARE(row[1].toDouble(), c1[i % 3]);
        QCOMPARE(row[2].toDouble(), k[i / 3]);
        for (int l = 0; l < 2; ++l) {
            const QByteArray success = row[3 + l * 8 + 1];
            QVERIFY(success == "0" || success == "1");
        }
    }
}

void TestRobustnessWindow::invalidStudyIsRefusedWithAMessage()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    RobustnessWindow* w = openWindow(lab);
    core::StudySpec spec = smallGrid(lab.bridge()->scenario());
    spec.axes[0].spacing = core::Spacing::Log;
    spec.axes[0].lo = -1.0;  // a log axis cannot reach zero or below
    w->setStudy(spec, core::StudyMetric::SettlingTime);
    QVERIFY(!w->runStudy());
    QVERIFY(!w->isRunning());
    QVERIFY(w->messageLabel()->text().startsWith(QStringLiteral("Not run:")));
    QVERIFY(w->results().empty());

    // A seed field left empty is not a seed: said so, nothing runs.
    w->setStudy(smallGrid(lab.bridge()->scenario()), core::StudyMetric::SettlingTime);
    auto* seed = w->form()->findChild<QLineEdit*>(QStringLiteral("studySeed"));
    QVERIFY(seed);
    seed->clear();
    QVERIFY(!w->runStudy());
    QVERIFY(w->messageLabel()->text().contains(QStringLiteral("seed")));
    QTest::keyClicks(seed, QStringLiteral("x42"));  // letters are not taken
    QCOMPARE(seed->text(), QStringLiteral("42"));
}

void TestRobustnessWindow::monteCarloShowsEveryRunInTheDistributions()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    RobustnessWindow* w = openWindow(lab);
    core::StudySpec spec;
    spec.base = lab.bridge()->scenario();
    spec.base.duration = 3.0;
    spec.form = core::StudyForm::MonteCarlo;
    spec.runs = 12;
    spec.random = {{"x0.1", core::DistributionKind::Uniform, -0.05, 0.05}};
    w->setStudy(spec, core::StudyMetric::SettlingTime);
    QCOMPARE(w->form()->formBox()->currentIndex(), 1);  // the form shows Monte-Carlo
    QVERIFY(runToEnd(w));
    QCOMPARE(w->results().size(), std::size_t{12});
    // Each controller's histograms hold every run that has a value; the runs without one are the
    // rest of the 12 (never settled, or stopped early).
    for (int which = 0; which < 2; ++which) {
        const core::StudyMetric m = which == 0 ? core::StudyMetric::SettlingTime : core::StudyMetric::RmsULastSecond;
        for (int lane = 0; lane < 2; ++lane) {
            const QwtPlotHistogram* h = w->distributions()->histogram(which, lane);
            double counted = 0.0;
            for (std::size_t i = 0; i < h->dataSize(); ++i) counted += h->sample(static_cast<int>(i)).value;
            std::size_t without = 0;
            for (const core::CellResult& c : w->results())
                if (!std::isfinite(core::metricValue(c.lanes[static_cast<std::size_t>(lane)], m))) ++without;
            QCOMPARE(counted + static_cast<double>(without), 12.0);
        }
    }
    QVERIFY(w->summary()->text().contains(QStringLiteral("/12")));  // success counted over all 12 runs
}

void TestRobustnessWindow::savedStudyOpensAgainAndMapsExport()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    QStringList warnings;  // answered here: a real message box would wait for a click
    lab.prompts().warn = [&warnings](const QString&, const QString& text) { warnings << text; };
    RobustnessWindow* w = openWindow(lab);
    core::StudySpec spec = smallGrid(lab.bridge()->scenario());
    spec.axes[1].spacing = core::Spacing::Log;  // k from 2 to 4, log: 2, 2√2, 4
    spec.perCellSeed = false;
    spec.success.settleWithin = 2.5;
    spec.seed = (std::uint64_t{1} << 40) + 3;  // past a spin box's 2^31 − 1: kept, not clamped
    w->setStudy(spec, core::StudyMetric::PeakAbsU);
    QTemporaryDir dir;
    const QString study = dir.filePath(QStringLiteral("study.json"));
    QVERIFY(w->saveStudy(study));

    RobustnessWindow::Host host;  // a second window, not tied to the lab
    RobustnessWindow again(host);
    QVERIFY(again.openStudy(study));
    const core::StudySpec back = again.form()->spec(again.base());
    QCOMPARE(back.axes.size(), std::size_t{2});
    QCOMPARE(back.axes[0].name, std::string("c1"));
    QCOMPARE(back.axes[1].name, std::string("k"));
    QCOMPARE(back.axes[1].spacing, core::Spacing::Log);
    QCOMPARE(back.axes[1].points, 3);
    QCOMPARE(back.perCellSeed, false);
    QCOMPARE(back.success.settleWithin, 2.5);
    QCOMPARE(back.seed, std::uint64_t{1099511627779});
    QCOMPARE(again.form()->metric(), core::StudyMetric::PeakAbsU);
    QCOMPARE(back.base.duration, 0.5);
    // The log axis's middle point is the geometric mean of its ends: √(2 · 4) = 2√2.
    QCOMPARE(core::cellValues(back, 3)[1], 2.0 * std::sqrt(2.0));

    QVERIFY(!w->exportMaps(dir.filePath(QStringLiteral("maps.png"))));  // nothing has run yet
    QCOMPARE(warnings.size(), 1);
    QVERIFY(runToEnd(w));
    QVERIFY(!w->maps()->cellText(5).isEmpty());
    const QString png = dir.filePath(QStringLiteral("maps.png"));
    QVERIFY(w->exportMaps(png));
    const QImage image(png);
    QVERIFY(!image.isNull());
    QVERIFY(image.width() > image.height());  // three maps side by side
    const QString svg = dir.filePath(QStringLiteral("maps.svg"));
    QVERIFY(w->exportMaps(svg));
    QFile f(svg);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.readAll().contains("<svg"));
    QVERIFY(!w->exportMaps(dir.filePath(QStringLiteral("maps.bmp"))));  // only PNG and SVG
    QVERIFY(w->messageLabel()->text().contains(QStringLiteral("NOT saved")));
    QCOMPARE(warnings.size(), 2);
}

void TestRobustnessWindow::pickersListEveryStudyVariableWithItsRange()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    RobustnessWindow* w = openWindow(lab);
    const std::vector<core::StudyVariableInfo> vars = core::studyVariables("pendubot");
    auto* x = w->form()->findChild<QComboBox*>(QStringLiteral("studyAxisName1"));
    QVERIFY(x);
    QCOMPARE(x->count(), static_cast<int>(vars.size()));
    for (std::size_t i = 0; i < vars.size(); ++i) {
        QCOMPARE(x->itemData(static_cast<int>(i)).toString(), QString::fromStdString(vars[i].name));
        QVERIFY(x->itemText(static_cast<int>(i)).startsWith(QString::fromStdString(vars[i].label)));
        if (!vars[i].unit.empty())
            QVERIFY(x->itemText(static_cast<int>(i)).contains(QString::fromStdString(vars[i].unit)));
    }
    // Choosing a variable puts its default range in the fields.
    x->setFocus();
    const int before = x->currentIndex();
    QTest::keyClick(x, Qt::Key_Down);
    QCOMPARE(x->currentIndex(), before + 1);
    const core::StudyVariableInfo& v = vars[static_cast<std::size_t>(before + 1)];
    const core::StudySpec s = w->form()->spec(lab.bridge()->scenario());
    QCOMPARE(s.axes[0].name, v.name);
    QCOMPARE(s.axes[0].lo, std::round(v.lo * 1e4) / 1e4);  // the field shows four decimals
    QCOMPARE(s.axes[0].hi, std::round(v.hi * 1e4) / 1e4);
}

void TestRobustnessWindow::hoverShowsTheCellsValues()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    RobustnessWindow* w = openWindow(lab);
    w->setStudy(smallGrid(lab.bridge()->scenario()), core::StudyMetric::SettlingTime);
    QVERIFY(runToEnd(w));
    ui::StudyMapPlot* map = w->maps()->maps()[0];
    const auto at = pointOf(map, 7);  // ix = 1, iy = 2: c1 = 6, k = 4
    QVERIFY(at);
    QHelpEvent help(QEvent::ToolTip, *at, map->canvas()->mapToGlobal(*at));
    QCoreApplication::sendEvent(map->canvas(), &help);
    QTRY_VERIFY(QToolTip::isVisible());
    const QString text = QToolTip::text();
    QVERIFY2(text.contains(QStringLiteral("Cell 7")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral(" = 6<")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral(" = 4<")), qPrintable(text));
    QVERIFY(text.contains(QStringLiteral("HRSMC")) && text.contains(QStringLiteral("HRFSMC")));
}

void TestRobustnessWindow::oneAxisGridIsOneRowOfCells()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    RobustnessWindow* w = openWindow(lab);
    core::StudySpec spec = smallGrid(lab.bridge()->scenario());
    spec.axes.resize(1);  // c1 only: 5, 6, 7
    w->setStudy(spec, core::StudyMetric::Success);
    auto* second = w->form()->findChild<QCheckBox*>(QStringLiteral("studyAxis2"));
    QVERIFY(second);
    QVERIFY(!second->isChecked());  // the form shows a one-axis study
    QVERIFY(runToEnd(w));
    QCOMPARE(w->results().size(), std::size_t{3});
    for (const ui::StudyMapPlot* map : w->maps()->maps())
        for (std::size_t i = 0; i < 3; ++i) QVERIFY2(pointOf(map, i).has_value(), qPrintable(QString::number(i)));
    const double c1[] = {5, 6, 7};
    for (const core::CellResult& c : w->results()) {
        QCOMPARE(c.values.size(), std::size_t{1});
        QCOMPARE(c.values[0], c1[c.index]);
    }
}

void TestRobustnessWindow::builtInStudiesOpenFromTheOpenButton()
{
    LabWindow lab(core::Scenario::paper("pendubot"));
    RobustnessWindow* w = openWindow(lab);
    auto* open = w->findChild<QToolButton*>(QStringLiteral("studyOpen"));
    QVERIFY(open && open->menu());
    const QStringList builtIn = io::builtInStudies();
    QVERIFY(builtIn.contains(QStringLiteral(":/studies/pendubot-map-16x16.json")));
    QCOMPARE(open->menu()->actions().size(), builtIn.size());
    QAction* map = nullptr;
    for (QAction* a : open->menu()->actions())
        if (a->text() == QStringLiteral("pendubot-map-16x16")) map = a;
    QVERIFY(map);
    map->trigger();
    const core::StudySpec s = w->form()->spec(w->base());
    QCOMPARE(s.form, core::StudyForm::Grid);
    QCOMPARE(s.axes.size(), std::size_t{2});
    QCOMPARE(core::cellCount(s), std::size_t{16 * 16});
    QCOMPARE(w->base().plant, std::string("pendubot"));
}

QTEST_MAIN(TestRobustnessWindow)
#include "tst_robustnesswindow.moc"
