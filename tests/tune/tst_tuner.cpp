// SPDX-License-Identifier: MIT
// The tuner: on a cost whose minimiser the test finds itself (IAE of x1 alone over c1, everything
// else fixed, by a fine 1-D scan of single runs) every single-objective algorithm gets close; every
// candidate lies in its bounds; the same seed gives the same record, bit for bit, on 1 and 2
// threads; NSGA-II's front is non-dominated and dominates the rest; a cancel keeps the best so far;
// a robust tuning beats the paper's gains on held-out draws measured by plain runs.
#include "batch/RunAndMeasure.h"
#include "plants/Plant.h"
#include "tune/Tuner.h"

#include <QTest>

#include <atomic>
#include <cmath>
#include <cstring>

using namespace hsmc;

namespace {

// Short runs keep the test in seconds: the Pendubot's paper case with HRSMC alone for 1.5 s.
core::Scenario shortCase()
{
    core::Scenario s = core::Scenario::paper("pendubot");
    s.lanes = {s.lanes[0]};
    s.duration = 1.5;
    return s;
}

core::TuneSetup c1Setup(core::TuneAlgorithm a, std::size_t budget)
{
    core::TuneSetup t;
    t.base = shortCase();
    t.free = {{"c1", 3.0, 7.0}};
    t.cost.terms = {{core::TuneMetric::IaeX1, 1.0}};
    t.algorithm = a;
    t.budget = budget;
    t.seed = 11;
    t.threads = 2;
    return t;
}

core::TuneResult run(const core::TuneSetup& t, const core::TuneHooks& hooks = {})
{
    auto r = core::tune(t, hooks);
    if (auto* why = std::get_if<std::string>(&r)) qFatal("%s", why->c_str());
    return std::get<core::TuneResult>(std::move(r));
}

// ∫|x1| dt of one plain run with c1 set: the route every cost is compared to.
double iaeX1(double c1)
{
    core::Scenario s = shortCase();
    s.lanes[0].params.c[0] = c1;
    const core::RunResult r = core::runAndMeasure(s);
    return r.finished() ? r.lanes[0].iae[0] : INFINITY;
}

bool sameBits(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

bool dominates(const std::vector<double>& a, const std::vector<double>& b)
{
    bool better = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i] > b[i]) return false;
        better = better || a[i] < b[i];
    }
    return better;
}

}  // namespace

class TestTuner : public QObject {
    Q_OBJECT
    double bestC1_ = 0.0;
    double bestIae_ = 0.0;

private slots:
    void initTestCase()
    {
        // The fine scan: 401 points over [3, 7], step 0.01.
        bestIae_ = INFINITY;
        for (int i = 0; i <= 400; ++i) {
            const double c1 = 3.0 + 0.01 * i;
            const double v = iaeX1(c1);
            if (v < bestIae_) {
                bestIae_ = v;
                bestC1_ = c1;
            }
        }
        QVERIFY(std::isfinite(bestIae_));
        // An interior minimiser, or the test would only check a bound.
        QVERIFY2(bestC1_ > 3.05 && bestC1_ < 6.95, qPrintable(QString::number(bestC1_)));
        qInfo("scan: min IAE(x1) = %.6g at c1 = %.2f", bestIae_, bestC1_);
    }

    void singleObjectiveReachesTheMinimiser_data()
    {
        QTest::addColumn<QString>("algorithm");
        for (const char* a : {"cmaes", "xnes", "de", "sade", "pso", "sga"}) QTest::newRow(a) << QString(a);
    }
    void singleObjectiveReachesTheMinimiser()
    {
        QFETCH(QString, algorithm);
        const auto a = core::tuneAlgorithmFromString(algorithm.toStdString());
        QVERIFY(a);
        const core::TuneResult r = run(c1Setup(*a, 100));
        QVERIFY(r.evaluations.size() <= 100);
        const core::TuneEvaluation& best = r.evaluations[r.best];
        const double c1 = best.values[0];
        qInfo("%s: c1 = %.4f, IAE = %.6g (%zu evaluations)", qPrintable(algorithm), c1, best.cost.cost,
              r.evaluations.size());
        // Stated tolerance: within 0.1 (1/s) of the scan's minimiser, and its cost within 0.5 % of
        // the scan's minimum (the scan's own step is 0.01).
        QVERIFY2(std::abs(c1 - bestC1_) < 0.1, qPrintable(QString::number(c1)));
        QVERIFY(best.cost.cost <= bestIae_ * 1.005);
        // The tuner's cost is the plain run's IAE at that c1.
        QCOMPARE(best.cost.cost, iaeX1(c1));
        QCOMPARE(r.tuned.lanes[0].params.c[0], c1);
    }

    void everyCandidateInItsBounds()
    {
        core::TuneSetup t = c1Setup(core::TuneAlgorithm::Cmaes, 64);
        t.free = {{"c1", 3.0, 7.0}, {"c2", {}, {}}, {"lambda1", {}, {}}, {"k", {}, {}}, {"eta", {}, {}}};
        t.cost.terms = {{core::TuneMetric::Iae, 1.0}, {core::TuneMetric::Chattering, 1e-3}};
        const double singular = core::singularLambda1(*core::makePlant("pendubot"), t.base.lanes[0].params);
        QVERIFY(std::abs(singular - 1.896) < 5e-3);  // the value the lab's help quotes
        for (const auto a :
             {core::TuneAlgorithm::Cmaes, core::TuneAlgorithm::Xnes, core::TuneAlgorithm::De, core::TuneAlgorithm::Sade,
              core::TuneAlgorithm::Pso, core::TuneAlgorithm::Sga, core::TuneAlgorithm::Nsga2}) {
            t.algorithm = a;
            const core::TuneResult r = run(t);
            QCOMPARE(r.parameters, (std::vector<std::string>{"c1", "c2", "lambda1", "k", "eta"}));
            for (const core::TuneEvaluation& e : r.evaluations) {
                QVERIFY(e.values[0] >= 3.0 && e.values[0] <= 7.0);
                QVERIFY(e.values[1] > 0.0 && e.values[1] < core::makePlant("pendubot")->slopeBounds()[1]);
                QVERIFY(e.values[2] <= 0.98 * singular);  // below the singular lambda1 with its margin
                QVERIFY(e.values[3] >= 0.0 && e.values[4] >= 0.0);
            }
        }
    }

    void sameSeedSameResultOnAnyThreadCount()
    {
        core::TuneSetup t = c1Setup(core::TuneAlgorithm::Cmaes, 48);
        t.free = {{"c1", 3.0, 7.0}, {"k", {}, {}}};
        t.robust = 3;
        for (const auto a : {core::TuneAlgorithm::Cmaes, core::TuneAlgorithm::Nsga2}) {
            t.algorithm = a;
            t.cost.terms = {{core::TuneMetric::IaeX1, 1.0}, {core::TuneMetric::Chattering, 1e-3}};
            t.threads = 1;
            const core::TuneResult one = run(t);
            t.threads = 2;
            const core::TuneResult two = run(t);
            QCOMPARE(one.evaluations.size(), two.evaluations.size());
            QCOMPARE(one.best, two.best);
            for (std::size_t i = 0; i < one.evaluations.size(); ++i) {
                QVERIFY(sameBits(one.evaluations[i].cost.cost, two.evaluations[i].cost.cost));
                for (std::size_t v = 0; v < one.evaluations[i].values.size(); ++v)
                    QVERIFY(sameBits(one.evaluations[i].values[v], two.evaluations[i].values[v]));
            }
            // Another seed explores differently (the seed is used).
            t.seed = 12;
            const core::TuneResult other = run(t);
            t.seed = 11;
            QVERIFY(!sameBits(other.evaluations.back().values[0], one.evaluations.back().values[0]));
        }
    }

    void paretoFrontIsNonDominated()
    {
        core::TuneSetup t = c1Setup(core::TuneAlgorithm::Nsga2, 64);
        t.free = {{"c1", 3.0, 7.0}, {"eta", {}, {}}};
        t.cost.terms = {{core::TuneMetric::SettlingTime, 1.0}, {core::TuneMetric::Chattering, 1.0}};
        const core::TuneResult r = run(t);
        QVERIFY(r.pareto.size() >= 2);
        for (const std::size_t a : r.pareto)
            for (const std::size_t b : r.pareto)
                QVERIFY(!dominates(r.evaluations[a].cost.objectives, r.evaluations[b].cost.objectives));
        // Every evaluation off the front is dominated by (or equal to) a point on it.
        for (const core::TuneEvaluation& e : r.evaluations) {
            if (std::find(r.pareto.begin(), r.pareto.end(), e.index) != r.pareto.end()) continue;
            bool covered = false;
            for (const std::size_t a : r.pareto)
                covered = covered || dominates(r.evaluations[a].cost.objectives, e.cost.objectives) ||
                          r.evaluations[a].cost.objectives == e.cost.objectives;
            QVERIFY(covered);
        }
    }

    void cancelKeepsTheBestSoFar()
    {
        std::atomic<bool> cancel{false};
        core::TuneHooks hooks;
        hooks.cancel = &cancel;
        std::size_t calls = 0;
        hooks.progress = [&](std::size_t done, std::size_t, double) {
            if (++calls == 3) cancel = true;
            QVERIFY(done > 0);
        };
        const core::TuneResult r = run(c1Setup(core::TuneAlgorithm::Cmaes, 100), hooks);
        QVERIFY(r.cancelled);
        QVERIFY(r.evaluations.size() < 100);
        for (const core::TuneEvaluation& e : r.evaluations) QVERIFY(r.evaluations[r.best].cost.cost <= e.cost.cost);
    }

    void robustTuningBeatsThePapersGainsOnHeldOutDraws()
    {
        // HRFSMC's five gains over 4 draws of 2 s runs; then both gain sets on 8 other draws, each
        // run on its own (runAndMeasure of the study's cell scenario), not through the tuner.
        core::TuneSetup t;
        t.base = core::Scenario::paper("pendubot");
        t.base.duration = 2.0;
        t.lane = 1;  // HRFSMC
        t.free = {{"c1", {}, {}}, {"c2", {}, {}}, {"lambda1", {}, {}}, {"k", {}, {}}, {"k1", {}, {}}};
        t.cost.terms = {{core::TuneMetric::Iae, 1.0}, {core::TuneMetric::Chattering, 1e-3}};
        t.robust = 4;
        t.budget = 64;
        t.seed = 3;
        t.threads = 2;
        const core::TuneResult r = run(t);
        core::Scenario lone = t.base;
        lone.lanes = {t.base.lanes[1]};
        const core::StudySpec held = core::drawStudy(lone, core::defaultDraws(lone), 8, core::heldOutSeed(t.seed));
        auto heldOutCost = [&](const core::ControllerParams& p) -> double {
            double sum = 0.0;
            for (std::size_t d = 0; d < 8; ++d) {
                core::CellScenario cs = core::cellScenario(held, d);
                if (cs.refused) return INFINITY;
                cs.scenario.lanes[0].params = p;
                const core::RunResult run = core::runAndMeasure(cs.scenario);
                if (!run.finished()) return INFINITY;
                const core::Metrics& m = run.lanes[0];
                sum += m.iae[0] + m.iae[2] + 1e-3 * m.chatteringIndex;
            }
            return sum / 8;
        };
        const double paper = heldOutCost(t.base.lanes[1].params);
        const double tuned = heldOutCost(r.tuned.lanes[1].params);
        qInfo("held-out mean cost: paper's gains %.6g, tuned %.6g", paper, tuned);
        QVERIFY(std::isfinite(paper));
        QVERIFY(tuned < paper);
    }

    void badSetupsAreRefused()
    {
        core::TuneSetup t = c1Setup(core::TuneAlgorithm::Nsga2, 100);
        QVERIFY(std::holds_alternative<std::string>(core::tune(t)));  // one term for nsga2
        t = c1Setup(core::TuneAlgorithm::Cmaes, 10);
        QVERIFY(std::holds_alternative<std::string>(core::tune(t)));  // budget below two populations
        t = c1Setup(core::TuneAlgorithm::Cmaes, 100);
        t.cost.terms[0].weight = -1.0;
        QVERIFY(std::holds_alternative<std::string>(core::tune(t)));
    }
};

QTEST_APPLESS_MAIN(TestTuner)
#include "tst_tuner.moc"
