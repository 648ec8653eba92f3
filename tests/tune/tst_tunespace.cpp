// SPDX-License-Identifier: MIT
// The tuner's search box against the theory: c_i below c_i0, lambda_1 on the paper's side of the
// singular weight (1.896 on the Pendubot, paper 1.826) with its 2 % margin, ≥ 0 gains, ordered
// peaks whatever the point of the box, and the cost's aggregates on hand-worked values.
#include "plants/Plant.h"
#include "study/StudySpec.h"
#include "tune/TuneCost.h"
#include "tune/TuneSpace.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace hsmc;

namespace {

core::TuneSpace space(const core::Scenario& s, const std::vector<core::FreeRequest>& free)
{
    auto made = core::TuneSpace::make(s, 0, free);
    if (auto* why = std::get_if<std::string>(&made)) qFatal("%s", why->c_str());
    return std::get<core::TuneSpace>(std::move(made));
}

std::string refusal(const core::Scenario& s, const std::vector<core::FreeRequest>& free)
{
    auto made = core::TuneSpace::make(s, 0, free);
    auto* why = std::get_if<std::string>(&made);
    return why ? *why : std::string();
}

}  // namespace

class TestTuneSpace : public QObject {
    Q_OBJECT
private slots:
    void slopeBelowItsBound()
    {
        const core::Scenario s = core::Scenario::paper("pendubot");
        const double c10 = core::makePlant("pendubot")->slopeBounds()[0];
        // A user range reaching c_10 is refused, not clamped.
        const std::string why = refusal(s, {{"c1", 1.0, c10}});
        QVERIFY2(why.find("c10") != std::string::npos, why.c_str());
        QVERIFY(!refusal(s, {{"c1", 0.0, 5.0}}).empty());
        // Inside: accepted as given.
        const core::TuneSpace ok = space(s, {{"c1", 1.0, 0.5 * c10}});
        QCOMPARE(ok.variables()[0].hi, 0.5 * c10);
    }

    void lambdaOnThePapersSide()
    {
        const core::Scenario s = core::Scenario::paper("pendubot");
        const double singular = core::singularLambda1(*core::makePlant("pendubot"), s.lanes[0].params);
        QVERIFY(std::abs(singular - 1.896) < 5e-3);  // the value
        // The default range 0.5 … 1.5 × 1.826 would cross it: it stops 2 % below.
        const core::TuneSpace d = space(s, {{"lambda1", {}, {}}});
        QVERIFY(std::abs(d.variables()[0].hi - 0.98 * singular) < 1e-12);
        QVERIFY(std::abs(d.variables()[0].lo - 0.5 * 1.826) < 1e-3);
        // A user range across it is refused.
        QVERIFY(!refusal(s, {{"lambda1", 1.5, 2.0}}).empty());
        QVERIFY(refusal(s, {{"lambda1", 1.0, 1.8}}).empty());
    }

    void gainsNonNegative()
    {
        const core::Scenario s = core::Scenario::paper("pendubot");
        QVERIFY(!refusal(s, {{"k", -1.0, 1.0}}).empty());
        QVERIFY(!refusal(s, {{"eta", -0.1, 1.0}}).empty());
        QVERIFY(!refusal(s, {{"c1", 2.0, 3.0}, {"c1", 2.0, 3.0}}).empty());
        QVERIFY(!refusal(s, {{"bogus", {}, {}}}).empty());
        // HRSMC (lane 0) does not read the fuzzy gain.
        QVERIFY(!refusal(s, {{"k1", {}, {}}}).empty());
    }

    void peaksStayOrdered()
    {
        core::Scenario s = core::Scenario::paper("pendubot");
        s.lanes = {s.lanes[1]};  // HRFSMC
        const core::TuneSpace sp = space(s, {{"peaks", {}, {}}, {"y1", {}, {}}});
        QCOMPARE(sp.dimension(), std::size_t{8});  // p1, six gaps, y1
        // Neighbouring single peaks are refused (they could cross).
        QVERIFY(!refusal(s, {{"p2", {}, {}}, {"p3", {}, {}}}).empty());
        QVERIFY(!refusal(s, {{"y2", -1.0, 1.0}}).empty());
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u01(0.0, 1.0);
        for (int trial = 0; trial < 500; ++trial) {
            std::vector<double> u(sp.dimension());
            for (double& x : u) x = u01(rng);
            if (trial == 0) std::fill(u.begin(), u.end(), 0.0);
            if (trial == 1) std::fill(u.begin(), u.end(), 1.0);
            const core::ControllerParams p = sp.apply(u);
            QVERIFY(!core::validate(p));
            for (int j = 1; j < core::kFuzzySets; ++j)
                QVERIFY(p.fuzzy.peaks[j] - p.fuzzy.peaks[j - 1] >= core::kMinPeakGap * (1 - 1e-12));
        }
        // The base gains encode and decode to themselves.
        const auto base = sp.encodeBase();
        QVERIFY(base);
        const core::ControllerParams back = sp.apply(*base);
        for (int j = 0; j < core::kFuzzySets; ++j)
            QVERIFY(std::abs(back.fuzzy.peaks[j] - s.lanes[0].params.fuzzy.peaks[j]) < 1e-12);
    }

    void bothControllersShareTheSurfaces()
    {
        // The paper's Pendubot: lane 0 HRSMC, lane 1 HRFSMC.
        const core::Scenario s = core::Scenario::paper("pendubot");
        QCOMPARE(s.lanes[0].controller, std::string("hrsmc"));
        QCOMPARE(s.lanes[1].controller, std::string("hrfsmc"));
        auto made = core::TuneSpace::make(s, std::vector<std::size_t>{0, 1},
                                          {{"c1", 3.0, 5.0}, {"eta", 0.5, 1.0}, {"k1", 0.2, 0.4}});
        QVERIFY(std::holds_alternative<core::TuneSpace>(made));
        const core::TuneSpace& sp = std::get<core::TuneSpace>(made);
        QCOMPARE(sp.dimension(), std::size_t{3});  // c1 is one variable for both lanes
        // The middle of the box: c1 = 4, eta = 0.75, k1 = 0.3.
        const std::vector<core::ControllerParams> lanes = sp.applyLanes({0.5, 0.5, 0.5});
        QCOMPARE(lanes.size(), std::size_t{2});
        QCOMPARE(lanes[0].c[0], 4.0);
        QCOMPARE(lanes[1].c[0], 4.0);
        QCOMPARE(lanes[0].eta, 0.75);                             // HRSMC's own
        QCOMPARE(lanes[1].eta, s.lanes[1].params.eta);            // HRFSMC does not read it
        QCOMPARE(lanes[1].fuzzy.k1, 0.3);                         // HRFSMC's own
        QCOMPARE(lanes[0].fuzzy.k1, s.lanes[0].params.fuzzy.k1);  // HRSMC does not read it
        QCOMPARE(lanes[0].c[1], s.lanes[0].params.c[1]);          // not free: as it was
        // A name neither reads is refused; the fuzzy peaks are HRFSMC's.
        auto bad = core::TuneSpace::make(s, std::vector<std::size_t>{0, 1}, {{"gamma", {}, {}}});
        QVERIFY(std::holds_alternative<std::string>(bad));
        auto peaks = core::TuneSpace::make(s, std::vector<std::size_t>{0, 1}, {{"peaks", {}, {}}});
        QVERIFY(std::holds_alternative<core::TuneSpace>(peaks));

        // The cost of both: the mean of the lanes' (1 and 3 → 2), their falls summed.
        core::CandidateCost a, b;
        a.cost = 1.0;
        a.objectives = {1.0, 4.0};
        a.metrics = {0.5, 2.0};
        a.failures = 1;
        b.cost = 3.0;
        b.objectives = {3.0, 0.0};
        b.metrics = {1.5, 1.0};
        const core::CandidateCost m = core::combineLanes({a, b});
        QCOMPARE(m.cost, 2.0);
        QCOMPARE(m.objectives, (std::vector<double>{2.0, 2.0}));
        QCOMPARE(m.metrics, (std::vector<double>{1.0, 1.5}));
        QCOMPARE(m.failures, std::size_t{1});
        QCOMPARE(m.lanes.size(), std::size_t{2});
        QCOMPARE(core::combineLanes({b}).cost, 3.0);  // one lane: its own cost
    }

    void aggregates()
    {
        const std::vector<double> v{4.0, 1.0, 3.0, 2.0};
        QCOMPARE(core::aggregate(v, {core::AggregateKind::Mean, 0}), 2.5);
        QCOMPARE(core::aggregate(v, {core::AggregateKind::Worst, 1}), 4.0);
        // Type-7 quantile: 1 + 0.9·3 = 3.7 → between 3 and 4 at 0.7: 3.7.
        QVERIFY(std::abs(core::aggregate(v, {core::AggregateKind::Quantile, 0.9}) - 3.7) < 1e-12);
        QVERIFY(core::aggregateFromString("q90"));
        QCOMPARE(core::aggregateFromString("q90")->q, 0.9);
        QVERIFY(!core::aggregateFromString("q100"));
        QVERIFY(!core::aggregateFromString("median"));
    }

    void failurePenalty()
    {
        // A run that fell at half its duration costs penalty · 1.5; one that never ran, 2 · penalty.
        core::RunResult fell;
        fell.status = core::RunStatus::Fell;
        fell.tEnd = 1.0;
        core::RunResult refused;
        refused.status = core::RunStatus::Refused;
        core::CostSpec spec;
        spec.terms = {{core::TuneMetric::Iae, 1.0}};
        spec.penalty = 100.0;
        const std::vector<core::RunResult> runs{fell, refused};
        const core::CandidateCost c = core::candidateCost(runs, spec, 2.0);
        QCOMPARE(c.failures, std::size_t{2});
        QCOMPARE(c.cost, (150.0 + 200.0) / 2);
    }
};

QTEST_APPLESS_MAIN(TestTuneSpace)
#include "tst_tunespace.moc"
