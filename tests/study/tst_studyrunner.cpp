// SPDX-License-Identifier: MIT
// Running a study: cases with a known answer (a c1 grid across the Pendubot's bound c_10, an
// initial-state grid whose corners have fallen before the run starts), determinism (thread
// count, cell order, pieces), each lane's outcome against a single run of that lane, progress,
// cancel and refused cells, and the metric names.
#include "Near.h"
#include "batch/RunAndMeasure.h"
#include "plants/Plant.h"
#include "study/StudyRunner.h"

#include <QTest>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <numbers>
#include <numeric>
#include <random>

using namespace hsmc;

namespace {

bool sameBits(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Every field bit for bit (NaN equals NaN here).
bool same(const core::LaneOutcome& a, const core::LaneOutcome& b)
{
    return a.status == b.status && a.success == b.success && sameBits(a.tEnd, b.tEnd) &&
           sameBits(a.settlingTime, b.settlingTime) && sameBits(a.iae, b.iae) && sameBits(a.peakAbsU, b.peakAbsU) &&
           sameBits(a.rmsULastSecond, b.rmsULastSecond) && sameBits(a.chatteringIndex, b.chatteringIndex);
}

bool same(const core::CellResult& a, const core::CellResult& b)
{
    if (a.index != b.index || a.message != b.message || a.values.size() != b.values.size() ||
        a.lanes.size() != b.lanes.size())
        return false;
    for (std::size_t v = 0; v < a.values.size(); ++v)
        if (!sameBits(a.values[v], b.values[v])) return false;
    for (std::size_t l = 0; l < a.lanes.size(); ++l)
        if (!same(a.lanes[l], b.lanes[l])) return false;
    return true;
}

std::vector<std::size_t> allCells(const core::StudySpec& s)
{
    std::vector<std::size_t> cells(core::cellCount(s));
    std::iota(cells.begin(), cells.end(), std::size_t{0});
    return cells;
}

// 70 cells (more than one runner chunk of 64) over c1 from the settling region into the falling
// one (the Pendubot with the paper's other gains falls or diverges from c1 ≈ 7.5 on).
core::StudySpec mixedStudy()
{
    core::StudySpec s;
    s.base = core::Scenario::paper("pendubot");
    s.base.duration = 1.0;
    s.axes = {{"c1", 4.5, 9.0, 70}};
    s.seed = 7;
    return s;
}

}  // namespace

class TestStudyRunner : public QObject {
    Q_OBJECT
private slots:
    void slopeGridAcrossTheBound();
    void initialStateGrid();
    void sameResultsAnyThreadsOrderOrPieces();
    void eachLaneIsItsOwnRun();
    void progressAndCancel();
    void refusedCellsAreNotRun();
    void metricNames();
};

void TestStudyRunner::slopeGridAcrossTheBound()
{
    // c1 from 4.5 to 72 in steps of 2.5, across c_10 = 66.97 (SPEC §4). validate does not refuse
    // c1 ≥ c_10 (the controller runs and fails), and neither does the study.
    const auto plant = core::makePlant("pendubot");
    const double c10 = plant->slopeBounds()[0];
    HSMC_COMPARE_NEAR(c10, 66.97, 0.005);
    core::StudySpec s;
    s.base = core::Scenario::paper("pendubot");
    s.axes = {{"c1", 4.5, 72.0, 28}};
    QVERIFY(!core::validate(s));
    QVERIFY(!core::cellScenario(s, 27).refused);
    const std::vector<core::CellResult> r = core::runCells(s, allCells(s));
    QCOMPARE(r.size(), std::size_t{28});
    int above = 0, wellBelow = 0;
    for (const core::CellResult& c : r) {
        const double c1 = c.values[0];
        QCOMPARE(c.lanes.size(), std::size_t{2});
        for (const core::LaneOutcome& o : c.lanes) {
            const QByteArray why = ("c1 = " + std::to_string(c1) + ": " + c.message).c_str();
            if (c1 >= c10) {
                // Past the bound the surface's zero dynamics are unstable: the run stops early.
                QVERIFY2(!o.success, why.constData());
                QVERIFY2(o.status == core::RunStatus::Diverged || o.status == core::RunStatus::Fell, why.constData());
                ++above;
            }
            if (c1 <= 7.0) {
                // Around the paper's c1 = 5.807, well inside the bound: settles within the 5 s run.
                QVERIFY2(o.success, why.constData());
                QCOMPARE(o.status, core::RunStatus::Running);
                QVERIFY(o.settlingTime > 0.0 && o.settlingTime <= 5.0);
                QVERIFY(std::isfinite(o.rmsULastSecond));
                ++wellBelow;
            }
        }
    }
    QCOMPARE(above, 2 * 3);      // 67, 69.5, 72
    QCOMPARE(wellBelow, 2 * 2);  // 4.5, 7
    const auto guides = core::studyGuides(s);
    QCOMPARE(guides.size(), std::size_t{1});
    QCOMPARE(guides[0].label, std::string("c₁₀ = 66.97"));
}

void TestStudyRunner::initialStateGrid()
{
    // x1(0) ∈ [−0.8, 1.0] × x3(0) ∈ [−1.0, 0.8], 5 × 5: the centre is the paper's x0 (0.1, −0.1),
    // which both controllers stabilise (the paper's section 5.1). At the corners (−0.8, −1.0) and
    // (1.0, 0.8) link 2's absolute angle x1 + x3 = ∓1.8 rad is past π/2: fallen before the first
    // sample. At the other two, x1 = 1.0 or −0.8 with link 2 upright: too far to catch.
    core::StudySpec s;
    s.base = core::Scenario::paper("pendubot");
    s.axes = {{"x0.1", -0.8, 1.0, 5}, {"x0.3", -1.0, 0.8, 5}};
    QVERIFY(!core::validate(s));
    const std::size_t corners[] = {0, 4, 20, 24}, centre = 12;
    std::vector<std::size_t> cells(std::begin(corners), std::end(corners));
    cells.push_back(centre);
    const std::vector<core::CellResult> r = core::runCells(s, cells);
    QCOMPARE(r.size(), std::size_t{5});
    for (std::size_t k = 0; k < 4; ++k)
        for (const core::LaneOutcome& o : r[k].lanes) QVERIFY2(!o.success, r[k].message.c_str());
    for (const std::size_t k : {std::size_t{0}, std::size_t{3}}) {
        QCOMPARE(std::abs(r[k].values[0] + r[k].values[1]), 1.8);
        for (const core::LaneOutcome& o : r[k].lanes) {
            QCOMPARE(o.status, core::RunStatus::Fell);
            QCOMPARE(o.tEnd, 0.0);
        }
    }
    HSMC_COMPARE_NEAR(r[4].values[0], 0.1, 1e-15);
    HSMC_COMPARE_NEAR(r[4].values[1], -0.1, 1e-15);
    for (const core::LaneOutcome& o : r[4].lanes) QVERIFY2(o.success, r[4].message.c_str());
}

void TestStudyRunner::sameResultsAnyThreadsOrderOrPieces()
{
    const core::StudySpec s = mixedStudy();
    const std::vector<std::size_t> cells = allCells(s);
    core::StudyRunOptions one;
    one.threads = 1;
    const std::vector<core::CellResult> reference = core::runCells(s, cells, one);
    QCOMPARE(reference.size(), cells.size());
    int succeeded = 0, stopped = 0;
    for (const auto& c : reference)
        for (const auto& o : c.lanes) {
            succeeded += o.success;
            stopped += o.status != core::RunStatus::Running;
        }
    QVERIFY(succeeded > 0 && stopped > 0);  // both kinds of cell are compared

    core::StudyRunOptions two;
    two.threads = 2;
    const std::vector<core::CellResult> parallel = core::runCells(s, cells, two);
    for (std::size_t i = 0; i < cells.size(); ++i) QVERIFY2(same(parallel[i], reference[i]), std::to_string(i).c_str());

    std::vector<std::size_t> shuffled = cells;
    std::mt19937 gen(3);
    std::shuffle(shuffled.begin(), shuffled.end(), gen);
    const std::vector<core::CellResult> mixed = core::runCells(s, shuffled, two);
    QCOMPARE(mixed.size(), cells.size());
    for (std::size_t k = 0; k < shuffled.size(); ++k) {
        QCOMPARE(mixed[k].index, shuffled[k]);  // in the order asked
        QVERIFY(same(mixed[k], reference[shuffled[k]]));
    }

    // In pieces of 5 and 23 cells, and one at a time with runCell.
    std::vector<core::CellResult> pieces;
    for (std::size_t first = 0; first < cells.size(); first += first % 2 ? 5 : 23) {
        const std::size_t n = std::min<std::size_t>(first % 2 ? 5 : 23, cells.size() - first);
        for (auto& c : core::runCells(s, std::span(cells).subspan(first, n), two)) pieces.push_back(std::move(c));
    }
    QCOMPARE(pieces.size(), cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) QVERIFY(same(pieces[i], reference[i]));
    for (std::size_t i = 0; i < cells.size(); i += 9) QVERIFY(same(core::runCell(s, i), reference[i]));
}

void TestStudyRunner::eachLaneIsItsOwnRun()
{
    // Lane l of a cell is runAndMeasure of the cell's scenario with lane l alone (RunOptions::lanes),
    // exactly; where neither lane stops, that is also the side-by-side run's lane l.
    const core::StudySpec s = mixedStudy();
    const std::vector<std::size_t> cells = allCells(s);
    const std::vector<core::CellResult> r = core::runCells(s, cells);
    bool sawLanesStopApart = false;
    for (std::size_t i = 0; i < cells.size(); i += 3) {
        const core::Scenario sc = core::cellScenario(s, i).scenario;
        for (std::size_t l = 0; l < 2; ++l) {
            core::RunOptions o;
            o.lanes = 1u << l;
            const core::RunResult single = core::runAndMeasure(sc, o);
            const core::LaneOutcome& got = r[i].lanes[l];
            QCOMPARE(got.status, single.status);
            QVERIFY(sameBits(got.tEnd, single.tEnd));
            QVERIFY(sameBits(got.settlingTime, single.lanes[0].settlingTimeAll()));
            QVERIFY(sameBits(got.iae, single.lanes[0].iae[0] + single.lanes[0].iae[2]));
            QVERIFY(sameBits(got.peakAbsU, single.lanes[0].peakAbsU));
            QVERIFY(sameBits(got.chatteringIndex, single.lanes[0].chatteringIndex));
            if (single.finished())
                QVERIFY(sameBits(got.rmsULastSecond, single.lanes[0].rmsULastSecond));
            else
                QVERIFY(std::isnan(got.rmsULastSecond));
            QCOMPARE(got.success, single.finished() && single.lanes[0].settlingTimeAll() <= s.success.settleWithin);
        }
        const core::RunResult both = core::runAndMeasure(sc);
        if (both.finished())
            for (std::size_t l = 0; l < 2; ++l) {
                QVERIFY(sameBits(r[i].lanes[l].iae, both.lanes[l].iae[0] + both.lanes[l].iae[2]));
                QVERIFY(sameBits(r[i].lanes[l].settlingTime, both.lanes[l].settlingTimeAll()));
            }
        sawLanesStopApart = sawLanesStopApart || r[i].lanes[0].tEnd != r[i].lanes[1].tEnd;
    }
    // One controller's fall does not end the other's run.
    QVERIFY(sawLanesStopApart);
}

void TestStudyRunner::progressAndCancel()
{
    const core::StudySpec s = mixedStudy();
    const std::vector<std::size_t> cells = allCells(s);
    std::vector<std::size_t> seen;
    std::size_t lastDone = 0;
    bool rising = true;
    core::StudyRunOptions o;
    o.threads = 2;
    o.progress = [&](std::size_t done, std::size_t total, const core::CellResult& cell) {
        rising = rising && done == lastDone + 1 && total == cells.size();
        lastDone = done;
        seen.push_back(cell.index);
    };
    const auto r = core::runCells(s, cells, o);
    QVERIFY(rising);
    QCOMPARE(seen.size(), cells.size());
    std::sort(seen.begin(), seen.end());
    QCOMPARE(seen, cells);

    // Cancelled after the first report: the cells not finished are left out, the rest whole.
    std::atomic<bool> cancel{false};
    std::size_t reported = 0;
    o.cancel = &cancel;
    o.progress = [&](std::size_t, std::size_t, const core::CellResult&) {
        ++reported;
        cancel = true;
    };
    const auto part = core::runCells(s, cells, o);
    QVERIFY(part.size() < cells.size());
    QCOMPARE(part.size(), reported);
    for (const core::CellResult& c : part) {
        QCOMPARE(c.lanes.size(), std::size_t{2});
        for (const auto& lane : c.lanes) QVERIFY(lane.status != core::RunStatus::Cancelled);
        QVERIFY(same(c, r[c.index]));
    }
    // Cancelled before it starts: nothing.
    QVERIFY(core::runCells(s, cells, o).empty());
}

void TestStudyRunner::refusedCellsAreNotRun()
{
    core::StudySpec s;
    s.base = core::Scenario::paper("pendubot");
    s.base.duration = 0.5;
    s.axes = {{"k", -1.0, 3.0, 3}};  // k = −1 is refused by the controller's own check
    const auto r = core::runCells(s, std::vector<std::size_t>{0, 1, 2});
    QCOMPARE(r.size(), std::size_t{3});
    QCOMPARE(r[0].lanes.size(), std::size_t{2});
    for (const auto& o : r[0].lanes) {
        QCOMPARE(o.status, core::RunStatus::Refused);
        QVERIFY(!o.success);
        QCOMPARE(o.tEnd, 0.0);
    }
    QVERIFY2(r[0].message.find("k = -1") != std::string::npos, r[0].message.c_str());
    for (const auto& o : r[1].lanes) QCOMPARE(o.status, core::RunStatus::Running);
    QVERIFY(r[1].message.empty());
}

void TestStudyRunner::metricNames()
{
    for (const core::StudyMetric m : core::kStudyMetrics) {
        QCOMPARE(core::metricFromId(core::metricId(m)), std::optional<core::StudyMetric>(m));
        QVERIFY(!core::metricLabel(m).empty());
    }
    QCOMPARE(core::metricId(core::StudyMetric::SettlingTime), std::string_view("settling_time"));
    QCOMPARE(core::metricUnit(core::StudyMetric::SettlingTime), std::string_view("s"));
    QVERIFY(!core::metricFromId("no-such-metric"));
    core::LaneOutcome o;
    o.success = true;
    o.iae = 0.25;
    QCOMPARE(core::metricValue(o, core::StudyMetric::Success), 1.0);
    QCOMPARE(core::metricValue(o, core::StudyMetric::Iae), 0.25);
}

QTEST_APPLESS_MAIN(TestStudyRunner)
#include "tst_studyrunner.moc"
